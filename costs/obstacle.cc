// Autodiff instantiation of the obstacle term.
#include "costs/obstacle.h"

#include "costs/constraint_forms.h"

namespace tebvs {

ceres::CostFunction* CreateObstaclePenalty(const ObstacleConstraint& c,
                                           const PenaltySpec<2>& spec) {
  return MakePenaltyCost<ObstacleConstraint, 3>(c, spec);
}

}  // namespace tebvs
