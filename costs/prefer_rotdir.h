// Preferred rotation direction (teb_local_planner's EdgePreferRotDir): on a
// segment a -> b with dir = +1 (prefer turning left, counter-clockwise) or -1
// (right),
//   g = -dir * wrap(th_b - th_a) <= 0
// taken with epsilon 0 and weight_prefer_rotdir: a turn the other way is
// penalized in proportion to its angle. teb_local_planner applies it to the
// first three segments of the band, while a direction is preferred
// (OptimizationOptions::prefer_rotdir; its oscillation recovery sets one). A
// preference, not a limit: no constraint family, never split (TEB-VS takes it
// as a penalty), not reported in the violations.
#ifndef TEBVS_COSTS_PREFER_ROTDIR_H_
#define TEBVS_COSTS_PREFER_ROTDIR_H_

#include "core/se2.h"
#include "costs/penalty_spec.h"

namespace tebvs {

struct PreferRotDirConstraint {
  static constexpr int kNumConstraints = 1;
  static constexpr bool kIsEquality = false;
  double dir;  // +1 left, -1 right

  template <typename T>
  bool operator()(const T* a, const T* b, T* g) const {
    g[0] = T(-dir) * NormalizeAngle(b[2] - a[2]);
    return true;
  }
};

// Blocks: pose a, pose b (3 each).
ceres::CostFunction* CreatePreferRotDirPenalty(const PreferRotDirConstraint& c,
                                               const PenaltySpec<1>& spec);

}  // namespace tebvs

#endif  // TEBVS_COSTS_PREFER_ROTDIR_H_
