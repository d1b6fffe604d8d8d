// Acceleration limits of a diff-drive or car-like robot (teb_local_planner:
// EdgeAcceleration, EdgeAccelerationStart, EdgeAccelerationGoal). With a =
// Acceleration(v1, v2, dt1, dt2) = 2 (v2 - v1) / (dt1 + dt2) and alpha likewise
// from omega:
//   g = [ a - acc_lim_x, -a - acc_lim_x, alpha - acc_lim_theta, -alpha -
//   acc_lim_theta ] <= 0
// Components 0-1 are the "acceleration" family, 2-3 "angular_acceleration".
//   middle: segments (a, b, dt1) and (b, c, dt2)
//   start:  the measured start velocity (v0, omega0), then segment (a, b, dt):
//   a = (v1 - v0)/dt goal:   segment (a, b, dt), then the goal velocity
//   (v_goal, 0): a = (v_goal - v)/dt
// With exact_arc_length every v is the arc length over dt (DiffDriveVelocity),
// as teb_local_planner's trajectory.exact_arc_length.
#ifndef TEBVS_COSTS_ACCELERATION_H_
#define TEBVS_COSTS_ACCELERATION_H_

#include "core/se2.h"
#include "costs/penalty_spec.h"

namespace tebvs {

namespace internal {
template <typename T>
void AccelerationLimits(const T& a, const T& alpha, double acc_lim_x,
                        double acc_lim_theta, T* g) {
  g[0] = a - T(acc_lim_x);
  g[1] = -a - T(acc_lim_x);
  g[2] = alpha - T(acc_lim_theta);
  g[3] = -alpha - T(acc_lim_theta);
}
}  // namespace internal

struct AccelerationConstraint {
  static constexpr int kNumConstraints = 4;
  static constexpr bool kIsEquality = false;
  double acc_lim_x;      // [m/s^2]
  double acc_lim_theta;  // [rad/s^2]
  bool exact_arc_length = false;
  // Poses a's and b's sin / cos (core/se2.h), or none.
  HeadingTrig* trig_a = nullptr;
  HeadingTrig* trig_b = nullptr;

  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, const T* dt1,
                  const T* dt2, T* g) const {
    T v1, w1, v2, w2;
    DiffDriveVelocity(a, b, dt1[0], &v1, &w1, exact_arc_length, trig_a);
    DiffDriveVelocity(b, c, dt2[0], &v2, &w2, exact_arc_length, trig_b);
    internal::AccelerationLimits(Acceleration(v1, v2, dt1[0], dt2[0]),
                                 Acceleration(w1, w2, dt1[0], dt2[0]),
                                 acc_lim_x, acc_lim_theta, g);
    return true;
  }
};

struct AccelerationStartConstraint {
  static constexpr int kNumConstraints = 4;
  static constexpr bool kIsEquality = false;
  double acc_lim_x;
  double acc_lim_theta;
  double start_v;      // measured linear velocity [m/s]
  double start_omega;  // measured angular velocity [rad/s]
  bool exact_arc_length = false;
  HeadingTrig* trig_a = nullptr;  // pose a's sin / cos, or none

  template <typename T>
  bool operator()(const T* a, const T* b, const T* dt, T* g) const {
    T v, w;
    DiffDriveVelocity(a, b, dt[0], &v, &w, exact_arc_length, trig_a);
    internal::AccelerationLimits(Acceleration(T(start_v), v, dt[0], dt[0]),
                                 Acceleration(T(start_omega), w, dt[0], dt[0]),
                                 acc_lim_x, acc_lim_theta, g);
    return true;
  }
};

struct AccelerationGoalConstraint {
  static constexpr int kNumConstraints = 4;
  static constexpr bool kIsEquality = false;
  double acc_lim_x;
  double acc_lim_theta;
  double goal_v;  // linear velocity wanted at the goal [m/s]; angular: 0
  bool exact_arc_length = false;
  HeadingTrig* trig_a = nullptr;  // pose a's sin / cos, or none

  template <typename T>
  bool operator()(const T* a, const T* b, const T* dt, T* g) const {
    T v, w;
    DiffDriveVelocity(a, b, dt[0], &v, &w, exact_arc_length, trig_a);
    internal::AccelerationLimits(Acceleration(v, T(goal_v), dt[0], dt[0]),
                                 Acceleration(w, T(0.0), dt[0], dt[0]),
                                 acc_lim_x, acc_lim_theta, g);
    return true;
  }
};

// Blocks: poses a, b, c (3 each), dt1, dt2 (1 each).
ceres::CostFunction* CreateAccelerationPenalty(const AccelerationConstraint& c,
                                               const PenaltySpec<4>& spec);
// Blocks: pose a, pose b (3 each), dt (1).
ceres::CostFunction* CreateAccelerationStartPenalty(
    const AccelerationStartConstraint& c, const PenaltySpec<4>& spec);
ceres::CostFunction* CreateAccelerationGoalPenalty(
    const AccelerationGoalConstraint& c, const PenaltySpec<4>& spec);

}  // namespace tebvs

#endif  // TEBVS_COSTS_ACCELERATION_H_
