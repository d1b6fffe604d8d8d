// Autodiff instantiation of the kinematics term.
#include "costs/kinematics.h"

#include "costs/constraint_forms.h"

namespace tebvs {

ceres::CostFunction* CreateKinematicsPenalty(const KinematicsConstraint& c,
                                             const PenaltySpec<1>& spec) {
  return MakePenaltyCost<KinematicsConstraint, 3, 3>(c, spec);
}

ceres::CostFunction* CreateKinematicsPenalty(const PenaltySpec<1>& spec) {
  return MakePenaltyCost<KinematicsConstraint, 3, 3>(KinematicsConstraint{},
                                                     spec);
}

}  // namespace tebvs
