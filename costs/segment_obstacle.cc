// Autodiff instantiation of the clearance between two poses.
#include "costs/segment_obstacle.h"

#include "costs/constraint_forms.h"

namespace tebvs {

ceres::CostFunction* CreateSegmentObstaclePenalty(
    const SegmentObstacleConstraint& c, const PenaltySpec<1>& spec) {
  return MakePenaltyCost<SegmentObstacleConstraint, 3, 3>(c, spec);
}

}  // namespace tebvs
