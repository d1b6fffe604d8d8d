// Acceleration limits of a holonomic (omni) robot (teb_local_planner:
// EdgeAccelerationHolonomic and its start / goal variants). Each segment's (vx,
// vy, omega) is taken in the frame of its first pose (OmniVelocity); with a =
// Acceleration(...) per axis:
//   g = [ ax - acc_lim_x, -ax - acc_lim_x, ay - acc_lim_y, -ay - acc_lim_y,
//         alpha - acc_lim_theta, -alpha - acc_lim_theta ] <= 0
// Components 0-3 are the "acceleration" family, 4-5 "angular_acceleration".
#ifndef TEBVS_COSTS_OMNI_ACCELERATION_H_
#define TEBVS_COSTS_OMNI_ACCELERATION_H_

#include "core/se2.h"
#include "costs/penalty_spec.h"

namespace tebvs {

struct OmniAccelerationLimits {
  double acc_lim_x;      // [m/s^2]
  double acc_lim_y;      // [m/s^2]
  double acc_lim_theta;  // [rad/s^2]

  template <typename T>
  void Fill(const T& ax, const T& ay, const T& alpha, T* g) const {
    g[0] = ax - T(acc_lim_x);
    g[1] = -ax - T(acc_lim_x);
    g[2] = ay - T(acc_lim_y);
    g[3] = -ay - T(acc_lim_y);
    g[4] = alpha - T(acc_lim_theta);
    g[5] = -alpha - T(acc_lim_theta);
  }
};

struct OmniAccelerationConstraint {
  static constexpr int kNumConstraints = 6;
  static constexpr bool kIsEquality = false;
  OmniAccelerationLimits limits;

  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, const T* dt1,
                  const T* dt2, T* g) const {
    T x1, y1, w1, x2, y2, w2;
    OmniVelocity(a, b, dt1[0], &x1, &y1, &w1);
    OmniVelocity(b, c, dt2[0], &x2, &y2, &w2);
    limits.Fill(Acceleration(x1, x2, dt1[0], dt2[0]),
                Acceleration(y1, y2, dt1[0], dt2[0]),
                Acceleration(w1, w2, dt1[0], dt2[0]), g);
    return true;
  }
};

struct OmniAccelerationStartConstraint {
  static constexpr int kNumConstraints = 6;
  static constexpr bool kIsEquality = false;
  OmniAccelerationLimits limits;
  double start_vx, start_vy, start_omega;  // measured, robot frame

  template <typename T>
  bool operator()(const T* a, const T* b, const T* dt, T* g) const {
    T x, y, w;
    OmniVelocity(a, b, dt[0], &x, &y, &w);
    limits.Fill(Acceleration(T(start_vx), x, dt[0], dt[0]),
                Acceleration(T(start_vy), y, dt[0], dt[0]),
                Acceleration(T(start_omega), w, dt[0], dt[0]), g);
    return true;
  }
};

struct OmniAccelerationGoalConstraint {
  static constexpr int kNumConstraints = 6;
  static constexpr bool kIsEquality = false;
  OmniAccelerationLimits limits;
  double goal_vx;  // wanted at the goal; vy and omega: 0

  template <typename T>
  bool operator()(const T* a, const T* b, const T* dt, T* g) const {
    T x, y, w;
    OmniVelocity(a, b, dt[0], &x, &y, &w);
    limits.Fill(Acceleration(x, T(goal_vx), dt[0], dt[0]),
                Acceleration(y, T(0.0), dt[0], dt[0]),
                Acceleration(w, T(0.0), dt[0], dt[0]), g);
    return true;
  }
};

ceres::CostFunction* CreateOmniAccelerationPenalty(
    const OmniAccelerationConstraint& c, const PenaltySpec<6>& spec);
ceres::CostFunction* CreateOmniAccelerationStartPenalty(
    const OmniAccelerationStartConstraint& c, const PenaltySpec<6>& spec);
ceres::CostFunction* CreateOmniAccelerationGoalPenalty(
    const OmniAccelerationGoalConstraint& c, const PenaltySpec<6>& spec);

}  // namespace tebvs

#endif  // TEBVS_COSTS_OMNI_ACCELERATION_H_
