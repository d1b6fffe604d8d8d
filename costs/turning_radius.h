// Minimum turning radius of a car-like robot (teb_local_planner's
// EdgeKinematicsCarlike second component, epsilon 0): with R = |d| / |wrap(th_b
// - th_a)| (TurningRadius, core/se2.h),
//   g = min_turning_radius - R <= 0              Family "turning_radius".
// A segment that does not turn has R = 1e9 m and g far below zero.
#ifndef TEBVS_COSTS_TURNING_RADIUS_H_
#define TEBVS_COSTS_TURNING_RADIUS_H_

#include "core/se2.h"
#include "costs/penalty_spec.h"

namespace tebvs {

struct TurningRadiusConstraint {
  static constexpr int kNumConstraints = 1;
  static constexpr bool kIsEquality = false;
  double min_turning_radius;  // [m]

  template <typename T>
  bool operator()(const T* a, const T* b, T* g) const {
    g[0] = T(min_turning_radius) - TurningRadius(a, b);
    return true;
  }
};

// Blocks: pose a, pose b (3 each).
ceres::CostFunction* CreateTurningRadiusPenalty(
    const TurningRadiusConstraint& c, const PenaltySpec<1>& spec);

}  // namespace tebvs

#endif  // TEBVS_COSTS_TURNING_RADIUS_H_
