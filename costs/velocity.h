// Velocity limits of a diff-drive or car-like robot on one segment (pose a,
// pose b, dt):
//   g = [ v - max_vel_x,  -v - max_vel_x_backwards,  omega - max_vel_theta,
//         -omega - max_vel_theta ] <= 0
// with v, omega from DiffDriveVelocity (core/se2.h). Components 0-1 are the
// "velocity" family, 2-3 "angular_velocity". teb_local_planner: EdgeVelocity.
// With exact_arc_length, v is the arc length over dt (DiffDriveVelocity).
#ifndef TEBVS_COSTS_VELOCITY_H_
#define TEBVS_COSTS_VELOCITY_H_

#include "core/se2.h"
#include "costs/penalty_spec.h"

namespace tebvs {

struct VelocityConstraint {
  static constexpr int kNumConstraints = 4;
  static constexpr bool kIsEquality = false;
  double max_vel_x;            // [m/s]
  double max_vel_x_backwards;  // [m/s], magnitude
  double max_vel_theta;        // [rad/s]
  bool exact_arc_length = false;
  HeadingTrig* trig_a = nullptr;  // pose a's sin / cos (core/se2.h), or none

  template <typename T>
  bool operator()(const T* a, const T* b, const T* dt, T* g) const {
    T v, omega;
    DiffDriveVelocity(a, b, dt[0], &v, &omega, exact_arc_length, trig_a);
    g[0] = v - T(max_vel_x);
    g[1] = -v - T(max_vel_x_backwards);
    g[2] = omega - T(max_vel_theta);
    g[3] = -omega - T(max_vel_theta);
    return true;
  }
};

// Blocks: pose a (3), pose b (3), dt (1).
ceres::CostFunction* CreateVelocityPenalty(const VelocityConstraint& c,
                                           const PenaltySpec<4>& spec);

}  // namespace tebvs

#endif  // TEBVS_COSTS_VELOCITY_H_
