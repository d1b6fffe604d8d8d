// Velocity limits of a holonomic (omni) robot on one segment, velocities in the
// frame of the segment's first pose (OmniVelocity, core/se2.h):
//   g = [ vx - max_vel_x, -vx - max_vel_x_backwards, vy - max_vel_y, -vy -
//   max_vel_y,
//         omega - max_vel_theta, -omega - max_vel_theta, |(vx, vy)| -
//         max_vel_trans ] <= 0
// The coupled translational limit is the last component (teb_local_planner's
// EdgeVelocityHolonomic shrinks the x and y limits instead; this is the same
// set, written directly). Components 0-3 and 6 are the "velocity" family, 4-5
// "angular_velocity".
#ifndef TEBVS_COSTS_OMNI_VELOCITY_H_
#define TEBVS_COSTS_OMNI_VELOCITY_H_

#include "core/se2.h"
#include "costs/penalty_spec.h"

namespace tebvs {

struct OmniVelocityConstraint {
  static constexpr int kNumConstraints = 7;
  static constexpr bool kIsEquality = false;
  double max_vel_x;            // [m/s]
  double max_vel_x_backwards;  // [m/s]
  double max_vel_y;            // [m/s]
  double max_vel_theta;        // [rad/s]
  double max_vel_trans;        // [m/s]

  template <typename T>
  bool operator()(const T* a, const T* b, const T* dt, T* g) const {
    T vx, vy, omega;
    OmniVelocity(a, b, dt[0], &vx, &vy, &omega);
    g[0] = vx - T(max_vel_x);
    g[1] = -vx - T(max_vel_x_backwards);
    g[2] = vy - T(max_vel_y);
    g[3] = -vy - T(max_vel_y);
    g[4] = omega - T(max_vel_theta);
    g[5] = -omega - T(max_vel_theta);
    g[6] = SafeNorm(vx, vy) - T(max_vel_trans);
    return true;
  }
};

// Blocks: pose a (3), pose b (3), dt (1).
ceres::CostFunction* CreateOmniVelocityPenalty(const OmniVelocityConstraint& c,
                                               const PenaltySpec<7>& spec);

}  // namespace tebvs

#endif  // TEBVS_COSTS_OMNI_VELOCITY_H_
