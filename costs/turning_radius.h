// Minimum turning radius of a car-like robot (teb_local_planner's
// EdgeKinematicsCarlike second component, epsilon 0): with R = |d| / |wrap(th_b
// - th_a)| (TurningRadius, core/se2.h),
//   g = min_turning_radius - R <= 0              Family "turning_radius".
// This radius form is classic TEB's penalty (and TEB-VS's classic phase) and
// the reported violation; a straight segment has R = 1e9 m and g far below
// zero, which only the split form below would have carried in a slack.
//
// TEB-VS's split components (SplitForm, constraint_forms.h's kHasSplitForm)
// take the same bound in angle form, without the 1 / dtheta:
//   g = (|wrap(th_b - th_a)| * min_turning_radius - |d|) / split_length <= 0,
// split_length the length of a reference segment (teb/terms.cc: dt_ref at
// max_vel_x), so g is the segment's turn in units of the largest turn a
// reference segment may make minus its length in units of that segment's.
// It is feasible exactly where the radius form is (R >= min_turning_radius,
// or a segment that does not turn), its derivative is bounded
// (min_turning_radius / split_length per radian, 1 / split_length per metre)
// and an inactive component's g lies in [-|d| / split_length, 0] without a
// cap. The radius form's derivative is 1 / |dtheta| per metre of length and
// R^2 / |d| per radian: near the goal, where the remaining turn needs a
// radius just below min_turning_radius, TEB-VS's warm plans ended at primal
// residuals of 0.5 to 3 and grew the band to max_samples poses (planning
// 70-190 ms per cycle, a 33.8 s run; docs/design.md, "Turning radius of a
// car-like robot in closed loop"). The radius form split (before the angle
// form, and without the cap of R at 1.5 min_turning_radius that this form
// made unneeded) made a warm TEB-VS plan whose band first drove backwards
// diverge to max_samples poses and 13055 s: a straight segment's slack was
// 1e9.
#ifndef TEBVS_COSTS_TURNING_RADIUS_H_
#define TEBVS_COSTS_TURNING_RADIUS_H_

#include <cmath>

#include "core/se2.h"
#include "costs/penalty_spec.h"

namespace tebvs {

struct TurningRadiusConstraint {
  static constexpr int kNumConstraints = 1;
  static constexpr bool kIsEquality = false;
  static constexpr bool kHasSplitForm = true;
  double min_turning_radius;  // [m]
  double split_length = 1.0;  // [m], > 0: the split form's unit of length

  // The radius form (classic TEB, violations).
  template <typename T>
  bool operator()(const T* a, const T* b, T* g) const {
    g[0] = T(min_turning_radius) - TurningRadius(a, b);
    return true;
  }

  // The angle form (TEB-VS's split components), dimensionless.
  template <typename T>
  bool SplitForm(const T* a, const T* b, T* g) const {
    using std::abs;
    const T turn = abs(NormalizeAngle(b[2] - a[2]));
    g[0] = (turn * T(min_turning_radius) - SafeNorm(b[0] - a[0], b[1] - a[1])) /
           T(split_length);
    return true;
  }
};

// Blocks: pose a, pose b (3 each).
ceres::CostFunction* CreateTurningRadiusPenalty(
    const TurningRadiusConstraint& c, const PenaltySpec<1>& spec);

}  // namespace tebvs

#endif  // TEBVS_COSTS_TURNING_RADIUS_H_
