// Obstacle clearance with its inflation zone (teb_local_planner:
// EdgeInflatedObstacle and EdgeDynamicObstacle): with d the exact signed
// distance of the footprint at the pose to the obstacle (core/geometry.h;
// negative inside),
//   g = [ min_obstacle_dist - d,  inflation_dist - d ] <= 0
// Component 0 is the "clearance" family (or "dynamic_clearance" for a moving
// obstacle, whose shape the assembly predicts at the pose's time stamp),
// component 1 the inflation buffer. The derivative is exact almost everywhere:
// autodiff through the closed-form distance to the nearest feature pair, chosen
// again at every evaluation (no stale witness points).
//
// obstacle_cost_exponent (teb_local_planner's EdgeObstacle and
// EdgeInflatedObstacle; not its moving-obstacle edge): the clearance
// component's penalty e = max(0, min_obstacle_dist + eps - d) becomes
//   min_obstacle_dist * (e / min_obstacle_dist)^cost_exponent
// (the same at e = min_obstacle_dist, d = -eps; smaller below it for an
// exponent > 1, larger beyond it). 1, or min_obstacle_dist 0: unchanged. Only
// the penalty form is reshaped; g, its split form and the reported clearance
// are not.
#ifndef TEBVS_COSTS_OBSTACLE_H_
#define TEBVS_COSTS_OBSTACLE_H_

#include <cmath>

#include "core/footprint.h"
#include "core/geometry.h"
#include "costs/penalty_spec.h"

namespace tebvs {

struct ObstacleConstraint {
  static constexpr int kNumConstraints = 2;
  static constexpr bool kIsEquality = false;
  // Both read at every evaluation, neither copied (a copy of each was four
  // allocations per obstacle block, docs/design.md "Speed (issue 17)"): they
  // must outlive the constraint.
  const Footprint* footprint;  // robot frame
  // World frame: the scene's shape of a static obstacle; a moving obstacle's
  // prediction at the pose's time (its owner, TebProblem, re-predicts it in
  // place without a rebuild).
  const ConvexShape* obstacle;
  double min_obstacle_dist;    // [m]
  double inflation_dist;       // [m]
  double cost_exponent = 1.0;  // of the clearance component's penalty

  static constexpr bool kHasPenaltyShape = true;
  template <typename T>
  T PenaltyShape(int i, const T& shifted) const {
    if (i != 0 || cost_exponent == 1.0 || min_obstacle_dist <= 0.0)
      return shifted;
    using std::pow;
    return T(min_obstacle_dist) *
           pow(shifted / T(min_obstacle_dist), cost_exponent);
  }

  template <typename T>
  bool operator()(const T* pose, T* g) const {
    const T d = footprint->SignedDistanceTo(pose, *obstacle);
    g[0] = T(min_obstacle_dist) - d;
    g[1] = T(inflation_dist) - d;
    return true;
  }
};

// Blocks: pose (3).
ceres::CostFunction* CreateObstaclePenalty(const ObstacleConstraint& c,
                                           const PenaltySpec<2>& spec);

}  // namespace tebvs

#endif  // TEBVS_COSTS_OBSTACLE_H_
