// Autodiff instantiation of the velocity-dependent obstacle term.
#include "costs/velocity_obstacle_ratio.h"

#include "costs/constraint_forms.h"

namespace tebvs {

ceres::CostFunction* CreateVelocityObstacleRatioPenalty(
    const VelocityObstacleRatioConstraint& c, const PenaltySpec<4>& spec) {
  return MakePenaltyCost<VelocityObstacleRatioConstraint, 3, 3, 1>(c, spec);
}

}  // namespace tebvs
