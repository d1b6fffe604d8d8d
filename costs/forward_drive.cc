// Autodiff instantiation of the forward-drive term.
#include "costs/forward_drive.h"

#include "costs/constraint_forms.h"

namespace tebvs {

ceres::CostFunction* CreateForwardDrivePenalty(const ForwardDriveConstraint& c,
                                               const PenaltySpec<1>& spec) {
  return MakePenaltyCost<ForwardDriveConstraint, 3, 3>(c, spec);
}

ceres::CostFunction* CreateForwardDrivePenalty(const PenaltySpec<1>& spec) {
  return MakePenaltyCost<ForwardDriveConstraint, 3, 3>(ForwardDriveConstraint{},
                                                       spec);
}

}  // namespace tebvs
