// Autodiff instantiations of the omni acceleration terms.
#include "costs/omni_acceleration.h"

#include "costs/constraint_forms.h"

namespace tebvs {

ceres::CostFunction* CreateOmniAccelerationPenalty(
    const OmniAccelerationConstraint& c, const PenaltySpec<6>& spec) {
  return MakePenaltyCost<OmniAccelerationConstraint, 3, 3, 3, 1, 1>(c, spec);
}
ceres::CostFunction* CreateOmniAccelerationStartPenalty(
    const OmniAccelerationStartConstraint& c, const PenaltySpec<6>& spec) {
  return MakePenaltyCost<OmniAccelerationStartConstraint, 3, 3, 1>(c, spec);
}
ceres::CostFunction* CreateOmniAccelerationGoalPenalty(
    const OmniAccelerationGoalConstraint& c, const PenaltySpec<6>& spec) {
  return MakePenaltyCost<OmniAccelerationGoalConstraint, 3, 3, 1>(c, spec);
}

}  // namespace tebvs
