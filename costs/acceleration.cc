// Autodiff instantiations of the acceleration terms.
#include "costs/acceleration.h"

#include "costs/constraint_forms.h"

namespace tebvs {

ceres::CostFunction* CreateAccelerationPenalty(const AccelerationConstraint& c,
                                               const PenaltySpec<4>& spec) {
  return MakePenaltyCost<AccelerationConstraint, 3, 3, 3, 1, 1>(c, spec);
}
ceres::CostFunction* CreateAccelerationStartPenalty(
    const AccelerationStartConstraint& c, const PenaltySpec<4>& spec) {
  return MakePenaltyCost<AccelerationStartConstraint, 3, 3, 1>(c, spec);
}
ceres::CostFunction* CreateAccelerationGoalPenalty(
    const AccelerationGoalConstraint& c, const PenaltySpec<4>& spec) {
  return MakePenaltyCost<AccelerationGoalConstraint, 3, 3, 1>(c, spec);
}

}  // namespace tebvs
