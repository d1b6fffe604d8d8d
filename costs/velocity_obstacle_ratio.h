// The velocity-dependent obstacle term (teb_local_planner's
// EdgeVelocityObstacleRatio): near a static obstacle the speed limits shrink.
// With d the signed distance of the footprint at pose a to the obstacle,
//   ratio = obstacle_proximity_ratio_max_vel * clamp((d - lower) / (upper -
//           lower), 0, 1)
// (lower, upper: obstacle_proximity_lower_bound / _upper_bound; upper <= lower
// makes it a step at lower), and v, omega of the segment a -> b
// (DiffDriveVelocity, with exact_arc_length as the velocity term):
//   g = [ v - ratio max_vel_x, -v - ratio max_vel_x,
//         omega - ratio max_vel_theta, -omega - ratio max_vel_theta ] <= 0
// taken with epsilon 0 and weight_velocity_obstacle_ratio for every
// component. teb_local_planner bounds v to the interval [-ratio max_vel_x,
// ratio max_vel_x] in both directions, as here. A soft preference: no
// constraint family, never split (TEB-VS takes it as a penalty).
#ifndef TEBVS_COSTS_VELOCITY_OBSTACLE_RATIO_H_
#define TEBVS_COSTS_VELOCITY_OBSTACLE_RATIO_H_

#include "core/footprint.h"
#include "core/geometry.h"
#include "core/se2.h"
#include "costs/penalty_spec.h"

namespace tebvs {

struct VelocityObstacleRatioConstraint {
  static constexpr int kNumConstraints = 4;
  static constexpr bool kIsEquality = false;
  Footprint footprint;   // robot frame
  ConvexShape obstacle;  // world frame, static
  double max_vel_x;      // [m/s]
  double max_vel_theta;  // [rad/s]
  double ratio_max_vel;  // obstacle_proximity_ratio_max_vel
  double lower_bound;    // obstacle_proximity_lower_bound [m]
  double upper_bound;    // obstacle_proximity_upper_bound [m]
  bool exact_arc_length = false;

  // The ratio of the limits at clearance d, before ratio_max_vel.
  template <typename T>
  T ProximityRatio(const T& d) const {
    if (d < T(lower_bound)) return T(0.0);
    if (d > T(upper_bound) || upper_bound <= lower_bound) return T(1.0);
    return (d - T(lower_bound)) / T(upper_bound - lower_bound);
  }

  template <typename T>
  bool operator()(const T* a, const T* b, const T* dt, T* g) const {
    T v, omega;
    DiffDriveVelocity(a, b, dt[0], &v, &omega, exact_arc_length);
    const T ratio = T(ratio_max_vel) *
                    ProximityRatio(footprint.SignedDistanceTo(a, obstacle));
    const T v_max = ratio * T(max_vel_x);
    const T omega_max = ratio * T(max_vel_theta);
    g[0] = v - v_max;
    g[1] = -v - v_max;
    g[2] = omega - omega_max;
    g[3] = -omega - omega_max;
    return true;
  }
};

// Blocks: pose a (3), pose b (3), dt (1).
ceres::CostFunction* CreateVelocityObstacleRatioPenalty(
    const VelocityObstacleRatioConstraint& c, const PenaltySpec<4>& spec);

}  // namespace tebvs

#endif  // TEBVS_COSTS_VELOCITY_OBSTACLE_RATIO_H_
