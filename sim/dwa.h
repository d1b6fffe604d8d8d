// The Dynamic Window Approach (Fox, Burgard, Thrun 1997) as ROS's
// dwa_local_planner implements it, the baseline of `tebvs simulate`. Each
// cycle: sample (v, [vy,] omega) in the dynamic window reachable within one
// control period (vx_samples x vth_samples, inclusive of the window's ends,
// plus 0 where the window straddles it, as base_local_planner does; v >= 0 as
// with dwa_local_planner's default min_vel_x 0), roll each sample out at
// constant velocity for sim_time (points every sim_granularity metres or
// angular_sim_granularity radians, at most 10^4), drop rollouts whose footprint
// comes within footprint_padding of an obstacle within sim_time +
// stop_time_buffer, and score the rest as dwa_local_planner does, with
// distances in metres:
//   0.5 path_distance_bias (d_path(end) + d_path(front))
// + 0.5 goal_distance_bias (d_goal(end) + d_goal(front))
// + occdist_scale max over the rollout of 252 exp(-cost_scaling_factor d)
// where `end` is the rollout's last point, `front` the point
// forward_point_distance ahead of it, d_path the distance to the global path
// ahead, d_goal to the local goal (for `front`: the goal moved on by
// forward_point_distance along the path) and d the footprint's clearance (the
// costmap's inflation decay applied to the exact clearance). The lowest cost
// wins (ties: the faster sample). Near the final goal the `front` terms are
// dropped, and within xy_goal_tolerance the robot stops and turns in place to
// the goal heading (dwa_local_planner's LatchedStopRotateController). Not
// modelled: the oscillation cost and recovery behaviours of move_base.
#ifndef TEBVS_SIM_DWA_H_
#define TEBVS_SIM_DWA_H_

#include <memory>
#include <vector>

#include "core/footprint.h"
#include "core/options.h"
#include "sim/local_planner.h"

namespace tebvs {

class CollisionScene;

class DwaPlanner final : public LocalPlanner {
 public:
  // `scene` may be null (no obstacles).
  DwaPlanner(const PlannerConfig& config,
             std::shared_ptr<const CollisionScene> scene);
  const char* name() const override { return "dwa"; }
  void Reset() override { latched_ = false; }
  StatusOr<PlannerOutput> Compute(const PlannerInput& input) override;

  struct Sample {
    double v = 0.0, vy = 0.0, omega = 0.0;
    bool valid = false;  // collision-free
    double cost = 0.0;
  };
  // The samples of the last Compute() (empty when it turned in place).
  const std::vector<Sample>& samples() const { return samples_; }

 private:
  PlannerConfig config_;
  std::shared_ptr<const CollisionScene> scene_;
  Footprint footprint_;
  bool latched_ = false;  // within xy_goal_tolerance of the final goal
  std::vector<Sample> samples_;
};

}  // namespace tebvs

#endif  // TEBVS_SIM_DWA_H_
