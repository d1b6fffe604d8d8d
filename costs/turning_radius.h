// Minimum turning radius of a car-like robot (teb_local_planner's
// EdgeKinematicsCarlike second component, epsilon 0): with R = |d| / |wrap(th_b
// - th_a)| (TurningRadius, core/se2.h),
//   g = min_turning_radius - R <= 0              Family "turning_radius".
// R enters capped at kTurningRadiusCap * min_turning_radius: the bound and
// the penalty (zero for R above min_turning_radius) are unchanged, but an
// inactive component's g stays within [-(cap - 1) * min_turning_radius, 0]
// instead of reaching -1e9 for a straight segment, so TEB-VS's slack of it
// (v = -g) stays bounded and its derivative (R^2 / d per radian) stays
// moderate. Uncapped, a warm TEB-VS plan of a car-like robot whose band first
// drove backwards diverged to max_samples poses and a duration of 13055 s
// (docs/design.md, "Turning radius of a car-like robot in closed loop").
// The penalty's margin must stay 0 (teb/terms.cc): a margin above (cap - 1) *
// min_turning_radius would price capped straight segments.
#ifndef TEBVS_COSTS_TURNING_RADIUS_H_
#define TEBVS_COSTS_TURNING_RADIUS_H_

#include "core/se2.h"
#include "costs/penalty_spec.h"

namespace tebvs {

inline constexpr double kTurningRadiusCap = 1.5;

struct TurningRadiusConstraint {
  static constexpr int kNumConstraints = 1;
  static constexpr bool kIsEquality = false;
  double min_turning_radius;  // [m]

  template <typename T>
  bool operator()(const T* a, const T* b, T* g) const {
    const T radius = TurningRadius(a, b);
    const T cap = T(kTurningRadiusCap * min_turning_radius);
    g[0] = T(min_turning_radius) - (radius < cap ? radius : cap);
    return true;
  }
};

// Blocks: pose a, pose b (3 each).
ceres::CostFunction* CreateTurningRadiusPenalty(
    const TurningRadiusConstraint& c, const PenaltySpec<1>& spec);

}  // namespace tebvs

#endif  // TEBVS_COSTS_TURNING_RADIUS_H_
