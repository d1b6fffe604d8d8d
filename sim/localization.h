// The robot's idea of where it is, as a navigation stack has it
// (docs/simulation.md, "Localization"). Two models:
//
// - White noise (noise.odometry false, the default): the planner is given the
//   true pose plus independent N(0, pose_std) on x, y and the heading every
//   cycle (SimRobot::MeasuredPose).
// - Odometry (noise.odometry true): an odometry frame integrates the robot's
//   executed motion with slip, a slowly drifting error: each period's true
//   increment (in the robot frame) is scaled by 1 + e_s (distance) and
//   1 + e_w (angle) and the heading gets e_b dt more, where e_s, e_w, e_b are
//   independent first-order Gauss-Markov (Ornstein-Uhlenbeck) processes with
//   stationary stds odom_slip_std, odom_yaw_slip_std, odom_yaw_bias_std and
//   correlation time odom_slip_time, started from their stationary law. Every
//   1 / localization_rate seconds (AMCL) the map->odom estimate is reset so
//   that the estimated map pose is the true pose plus N(0, localization_std)
//   on x, y and N(0, localization_yaw_std) on the heading; between
//   corrections the estimate is fixed and the estimated map pose drifts with
//   odometry. A local planner plans in the odometry frame: the robot at its
//   odometry pose, the goal and the global path brought from the map frame
//   with the map->odom estimate, obstacles where the sensors see them
//   (relative to the true pose). Each cycle that picture is mapped into the
//   map frame by the true map->odom transform, a rigid motion that changes
//   nothing the planner computes, so the planner's robot is at its true pose,
//   the world's obstacles are exact and only the goal and the path carry the
//   localization error: goal_planner = T_true T_est^-1 goal_map.
//
// Deterministic for a seed: the odometry model owns its std::mt19937_64, so
// the robot's own draws are the same with and without it.
#ifndef TEBVS_SIM_LOCALIZATION_H_
#define TEBVS_SIM_LOCALIZATION_H_

#include <cstdint>
#include <random>

#include "tebvs/core/geometry.h"
#include "tebvs/core/options.h"
#include "tebvs/core/se2.h"

namespace tebvs {

// SE(2) helpers: a Pose2 read as the transform from its frame to the parent.
Pose2 Compose(const Pose2& a, const Pose2& b);  // a * b
Pose2 Inverse(const Pose2& a);
Vec2 Apply(const Pose2& a, const Vec2& p);  // a * p
// The relative motion from a to b in a's frame: a^-1 b.
Pose2 Between(const Pose2& a, const Pose2& b);

class OdometryModel {
 public:
  // `seed` is the run's seed (mixed internally so that the robot's stream is
  // not reused).
  OdometryModel(const SimulationOptions& sim, uint64_t seed);

  // The odometry frame coincides with the map at `start`; the estimate is
  // exact there (the robot starts localized).
  void Reset(const Pose2& start);

  // After the robot moved from `from` to `to` (true poses) in one control
  // period ending at time `t`: integrates the increment with slip, then
  // applies a map correction if one is due at t.
  void Step(const Pose2& from, const Pose2& to, double t);

  const Pose2& odom_pose() const { return odom_; }
  // The map->odom estimate T_est and the estimated map pose T_est * odom.
  const Pose2& map_from_odom_estimate() const { return estimate_; }
  Pose2 estimated_map_pose() const { return Compose(estimate_, odom_); }
  // The slip errors now (distance, angle, heading rate): for tests.
  double slip() const { return e_s_; }
  double yaw_slip() const { return e_w_; }
  double yaw_bias() const { return e_b_; }
  int corrections() const { return corrections_; }

  // The factor of the odometry-reported velocity (1 + e_s, 1 + e_w) and the
  // bias added to omega, for the velocity the planner is given.
  double VelocityScale() const { return 1.0 + e_s_; }
  double OmegaScale() const { return 1.0 + e_w_; }

 private:
  SimulationOptions sim_;
  std::mt19937_64 rng_;
  Pose2 odom_;
  Pose2 estimate_;  // map <- odom
  double e_s_ = 0.0, e_w_ = 0.0, e_b_ = 0.0;
  double next_correction_ = 0.0;
  int corrections_ = 0;
};

}  // namespace tebvs

#endif  // TEBVS_SIM_LOCALIZATION_H_
