#include "sim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <utility>

#include "collision/scene.h"
#include "core/footprint.h"
#include "core/geometry.h"
#include "sim/localization.h"
#include "sim/perception.h"

namespace tebvs {

const char* MotionPhaseName(MotionPhase p) {
  return p == MotionPhase::kRotation ? "rotation" : "linear";
}

const char* OutcomeName(Outcome o) {
  switch (o) {
    case Outcome::kReached:
      return "reached";
    case Outcome::kCollision:
      return "collision";
    case Outcome::kTimeout:
      return "timeout";
  }
  return "timeout";
}

const char* VariationSeriesName(VariationSeries s) {
  switch (s) {
    case kDvRotation:
      return "dv_rotation";
    case kDomegaRotation:
      return "domega_rotation";
    case kDvLinear:
      return "dv_linear";
    case kDomegaLinear:
      return "domega_linear";
    case kVariationSeriesCount:
      break;
  }
  return "?";
}

MotionPhase PhaseOf(const VelocityCommand& c, double phase_radius) {
  const double v = std::hypot(c.v, c.vy);
  return v < phase_radius * std::abs(c.omega) ? MotionPhase::kRotation
                                              : MotionPhase::kLinear;
}

VariationStats Stats(const std::vector<double>& values) {
  VariationStats s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / s.count;
  double sq = 0.0;
  for (double v : values) sq += (v - s.mean) * (v - s.mean);
  s.variance = sq / s.count;
  s.stddev = std::sqrt(s.variance);
  return s;
}

VariationSamples CommandVariation(const std::vector<TraceSample>& trace) {
  VariationSamples out;
  // A failed plan's stop command counts: the robot was sent it.
  for (size_t i = 1; i < trace.size(); ++i) {
    if (!trace[i].has_command) continue;
    const VelocityCommand& a = trace[i - 1].command;
    const VelocityCommand& b = trace[i].command;
    const bool rotation = trace[i].phase == MotionPhase::kRotation;
    out[rotation ? kDvRotation : kDvLinear].push_back(
        std::abs(std::hypot(b.v, b.vy) - std::hypot(a.v, a.vy)));
    out[rotation ? kDomegaRotation : kDomegaLinear].push_back(
        std::abs(b.omega - a.omega));
  }
  return out;
}

double Quantile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  size_t rank = static_cast<size_t>(std::ceil(p * n));
  rank = std::clamp<size_t>(rank, 1, n);
  return values[rank - 1];
}

TimeStats TimesOf(const std::vector<double>& values) {
  TimeStats t;
  if (values.empty()) return t;
  double sum = 0.0;
  for (double x : values) sum += x;
  t.mean = sum / values.size();
  t.p50 = Quantile(values, 0.5);
  t.p95 = Quantile(values, 0.95);
  t.max = *std::max_element(values.begin(), values.end());
  return t;
}

PathFollower::PathFollower(std::vector<Vec2> path, const GoalState& goal,
                           double lookahead, double prune_distance,
                           bool overwrite_orientation)
    : path_(std::move(path)),
      goal_(goal),
      lookahead_(lookahead),
      prune_distance_(prune_distance),
      overwrite_orientation_(overwrite_orientation) {
  const Vec2 g = goal.pose.position();
  if (!path_.empty() &&
      std::hypot(path_.back().x - g.x, path_.back().y - g.y) > 1e-9) {
    path_.push_back(g);
  }
  s_.assign(path_.size(), 0.0);
  for (size_t i = 1; i < path_.size(); ++i) {
    s_[i] = s_[i - 1] + std::hypot(path_[i].x - path_[i - 1].x,
                                   path_[i].y - path_[i - 1].y);
  }
}

double PathFollower::Remaining() const {
  return path_.size() < 2 ? 0.0 : std::max(0.0, s_.back() - progress_);
}

void PathFollower::Target(const Pose2& p, PlannerInput* in) {
  const Vec2 here = p.position();
  if (path_.size() < 2) {
    in->goal = goal_;
    in->final_goal = true;
    in->path.clear();
    return;
  }
  // Progress: the nearest projection within [progress - prune_distance,
  // progress + 2 lookahead] of arc length (the path behind that is pruned).
  const double total = s_.back();
  const double window = progress_ + 2.0 * lookahead_;
  const double from = std::max(0.0, progress_ - prune_distance_);
  double best_d = std::numeric_limits<double>::infinity();
  double best_s = progress_;
  for (size_t i = 0; i + 1 < path_.size(); ++i) {
    if (s_[i + 1] < from) continue;
    if (s_[i] > window) break;
    using geometry_internal::P2;
    // The part of the segment at or after `from`.
    const double len = s_[i + 1] - s_[i];
    const double u0 = len > 0 && s_[i] < from ? (from - s_[i]) / len : 0.0;
    const P2<double> a{path_[i].x + u0 * (path_[i + 1].x - path_[i].x),
                       path_[i].y + u0 * (path_[i + 1].y - path_[i].y)};
    P2<double> q;
    const double d = std::sqrt(geometry_internal::SegmentDistance2(
        P2<double>{here.x, here.y}, a,
        P2<double>{path_[i + 1].x, path_[i + 1].y}, &q));
    if (d < best_d - 1e-12) {
      best_d = d;
      best_s = std::max(s_[i], from) + std::hypot(q.x - a.x, q.y - a.y);
    }
  }
  progress_ = prune_distance_ > 0 ? best_s : std::max(progress_, best_s);
  const double target = progress_ + lookahead_;
  in->path.assign(1, here);
  if (target >= total) {
    for (size_t i = 0; i < path_.size(); ++i) {
      if (s_[i] > progress_) in->path.push_back(path_[i]);
    }
    in->goal = goal_;
    in->final_goal = true;
    return;
  }
  size_t k = 0;
  while (k + 2 < path_.size() && s_[k + 1] <= target) ++k;
  for (size_t i = 0; i <= k; ++i) {
    if (s_[i] > progress_) in->path.push_back(path_[i]);
  }
  const Vec2 a = path_[k], b = path_[k + 1];
  const double len = s_[k + 1] - s_[k];
  const double u = len > 0 ? (target - s_[k]) / len : 0.0;
  const Vec2 point{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
  in->path.push_back(point);
  double heading = std::atan2(b.y - a.y, b.x - a.x);
  if (overwrite_orientation_) {
    // teb_local_planner's estimateLocalGoalOrientation: the mean direction
    // of the next poses of a dense plan (three, about 0.1 m), the goal's
    // heading near the end.
    if (target + 0.1 >= total) {
      heading = goal_.pose.theta();
    } else {
      double sx = 0.0, sy = 0.0;
      for (double ds : {0.0, 0.05, 0.1}) {
        size_t j = k;
        while (j + 2 < path_.size() && s_[j + 1] <= target + ds) ++j;
        const double dir = std::atan2(path_[j + 1].y - path_[j].y,
                                      path_[j + 1].x - path_[j].x);
        sx += std::cos(dir);
        sy += std::sin(dir);
      }
      heading = std::atan2(sy, sx);
    }
  }
  in->goal.pose = Pose2(point.x, point.y, heading);
  in->goal.v = 0.0;
  in->final_goal = false;
}

namespace {

// The robot's true state at time t and its exact clearance.
TraceSample Observe(const RobotState& state, double t,
                    const CollisionScene* scene, const Footprint& footprint) {
  TraceSample s;
  s.t = t;
  s.pose = state.pose;
  s.v = state.v;
  s.vy = state.vy;
  s.omega = state.omega;
  s.clearance = scene ? scene->Clearance(footprint, state.pose, t).distance
                      : std::numeric_limits<double>::infinity();
  return s;
}

// What a run needs besides the planner: the scene the true pose is checked
// against, the footprint, and the robot at the start; the planner is reset.
struct Rig {
  std::shared_ptr<const CollisionScene> scene;
  Footprint footprint;
  SimRobot robot;
  OdometryModel odometry;  // used with noise.odometry
  bool use_odometry = false;
  std::optional<Perception> perception;  // with perception.perception
  int world_obstacles = 0;
  // Latency: the command in effect, and those computed but not yet in
  // effect, by increasing effective time.
  struct Pending {
    double effective = 0.0;
    VelocityCommand command;
  };
  VelocityCommand in_effect;
  std::deque<Pending> pending;
  SimulationOptions sim;
  std::vector<Obstacle> obstacles;  // the scenario's (for snapshots)

  // Sends `command`, computed at `t`, to take effect `latency` seconds later,
  // and executes the period [t, t_end]: the command in effect until then,
  // each pending one from its time. A newer command that takes effect before
  // an older pending one cancels it (the older one arrives stale).
  void Step(const VelocityCommand& command, double latency, double t,
            double t_end) {
    const Pose2 from = robot.state().pose;
    if (latency <= 0.0 && pending.empty()) {
      in_effect = command;
      robot.Step(command);  // bit for bit as without latency
    } else {
      const double e = t + std::max(0.0, latency);
      while (!pending.empty() && pending.back().effective >= e)
        pending.pop_back();
      pending.push_back({e, command});
      const double eps = 1e-9 * (t_end - t);
      const VelocityCommand start = [&] {
        // Those due at the period's start are in effect for all of it.
        while (!pending.empty() && pending.front().effective <= t + eps) {
          in_effect = pending.front().command;
          pending.pop_front();
        }
        return in_effect;
      }();
      std::vector<SimRobot::CommandSwitch> switches;
      while (!pending.empty() && pending.front().effective < t_end - eps) {
        switches.push_back(
            {pending.front().effective - t, pending.front().command});
        in_effect = pending.front().command;
        pending.pop_front();
      }
      robot.Step(start, switches);
    }
    if (use_odometry) odometry.Step(from, robot.state().pose, t_end);
  }
};
StatusOr<std::unique_ptr<Rig>> MakeRig(const Problem& world, int64_t seed,
                                       LocalPlanner* planner) {
  StatusOr<std::shared_ptr<const CollisionScene>> scene =
      CollisionScene::BuildIfAny(world);
  if (!scene.ok()) return scene.status();
  auto rig = std::make_unique<Rig>(
      Rig{std::move(scene).value(),
          Footprint::From(world.config.robot.footprint),
          SimRobot(world.config.robot, world.config.simulation,
                   static_cast<uint64_t>(seed)),
          OdometryModel(world.config.simulation, static_cast<uint64_t>(seed)),
          world.config.simulation.odometry,
          std::nullopt,
          static_cast<int>(world.obstacles.size()),
          // Before the first command takes effect the robot keeps its start
          // velocity.
          VelocityCommand(world.start.v, world.start.vy, world.start.omega),
          {},
          world.config.simulation,
          world.obstacles});
  if (world.config.simulation.perception)
    rig->perception.emplace(world, rig->scene, static_cast<uint64_t>(seed));
  rig->robot.Reset(world.start);
  rig->odometry.Reset(world.start.pose);
  planner->Reset();
  return rig;
}

// Within the goal tolerances of `goal`; unless free_goal_vel, stopped:
// |v|, |vy| below trans_stopped_vel and |omega| below theta_stopped_vel;
// with complete_global_plan and via-points along the global path
// (global_plan_viapoint_sep > 0), no via-point left ahead: at most that much
// of the path remains after the robot's progress along it
// (teb_local_planner's goal test, whose via-points are those of the pruned
// plan). A path through the goal before its end (a loop) is driven to the
// end.
bool AtGoal(const TraceSample& s, const Pose2& goal,
            const PlannerConfig& config, const PathFollower& follower) {
  const SimulationOptions& sim = config.simulation;
  const Pose2& p = s.pose;
  const bool stopped = config.trajectory.free_goal_vel ||
                       (std::abs(s.v) < sim.trans_stopped_vel &&
                        std::abs(s.vy) < sim.trans_stopped_vel &&
                        std::abs(s.omega) < sim.theta_stopped_vel);
  const double sep = config.trajectory.global_plan_viapoint_sep;
  const bool path_done =
      !sim.complete_global_plan || !(sep > 0.0) || follower.Remaining() <= sep;
  return stopped && path_done &&
         std::hypot(goal.x() - p.x(), goal.y() - p.y()) <=
             sim.xy_goal_tolerance &&
         std::abs(NormalizeAngle(goal.theta() - p.theta())) <=
             sim.yaw_goal_tolerance;
}

// The state, local goal and path ahead the planner is given
// (sim/localization.h): with the odometry model, the odometry-frame picture
// mapped into the map frame by the true map->odom transform; otherwise the
// white-noise pose.
// The frames of one cycle: the robot in the costmap's frame (odometry's, or
// the map's with the white-noise pose), the map placed in it, and the
// costmap's frame placed in the planner's.
struct Frames {
  Pose2 costmap_pose;
  Pose2 map_from_costmap;
  Pose2 planner_from_costmap;
};

Frames Localize(Rig* rig, PathFollower* follower, PlannerInput* in) {
  const RobotState& state = rig->robot.state();
  // Drawn in both models, so that the robot's stream does not depend on it.
  const Pose2 white = rig->robot.MeasuredPose();
  const Pose2 identity(0.0, 0.0, 0.0);
  if (!rig->use_odometry) {
    in->state.pose = white;
    in->state.v = state.v;
    in->state.vy = state.vy;
    in->state.omega = state.omega;
    follower->Target(in->state.pose, in);
    return Frames{white, identity, identity};
  }
  const OdometryModel& odo = rig->odometry;
  const Pose2 true_map_from_odom =
      Compose(state.pose, Inverse(odo.odom_pose()));
  const Pose2 planner_from_map =
      Compose(true_map_from_odom, Inverse(odo.map_from_odom_estimate()));
  follower->Target(odo.estimated_map_pose(), in);
  in->goal.pose = Compose(planner_from_map, in->goal.pose);
  for (Vec2& p : in->path) p = Apply(planner_from_map, p);
  in->state.pose = state.pose;
  // What odometry reports: the executed velocity with the current slip.
  in->state.v = state.v * odo.VelocityScale();
  in->state.vy = state.vy * odo.VelocityScale();
  in->state.omega = state.omega * odo.OmegaScale() + odo.yaw_bias();
  return Frames{odo.odom_pose(), odo.map_from_odom_estimate(),
                true_map_from_odom};
}

// Obstacles moved to where they are at time t (moving ones along their
// velocity).
std::vector<Obstacle> ObstaclesAt(const std::vector<Obstacle>& obstacles,
                                  double t) {
  std::vector<Obstacle> out = obstacles;
  for (Obstacle& o : out) {
    if (!o.dynamic) continue;
    const Vec2 d{o.velocity.x * t, o.velocity.y * t};
    auto move = [&d](Vec2& p) { p = Vec2{p.x + d.x, p.y + d.y}; };
    move(o.position);
    move(o.start);
    move(o.end);
    for (Vec2& v : o.vertices) move(v);
  }
  return out;
}

// Plan()'s picture for a plot: the scan, the costmap's cells and the
// obstacles the planner is given (`given`: null for the world's).
void TakeSnapshot(const Rig& rig, const Frames& f, const TraceSample& s,
                  const std::vector<Obstacle>* given,
                  const std::vector<Obstacle>& world,
                  PerceptionSnapshot* snap) {
  snap->t = s.t;
  snap->pose = s.pose;
  snap->obstacles = given ? *given : ObstaclesAt(world, s.t);
  if (!rig.perception) return;
  const std::optional<LaserScan>& scan = rig.perception->last_scan();
  if (scan) {
    snap->has_scan = true;
    snap->scan_origin = scan->origin;
    for (size_t i = 0; i < scan->ranges.size(); ++i) {
      const double r = scan->ranges[i];
      if (!std::isfinite(r)) continue;
      const double a = scan->origin.theta() + scan->Angle(static_cast<int>(i));
      snap->scan_hits.push_back({scan->origin.x() + r * std::cos(a),
                                 scan->origin.y() + r * std::sin(a)});
    }
  }
  const RollingCostmap& cm = rig.perception->costmap();
  for (const Vec2& c : cm.LethalCells())
    snap->costmap_cells.push_back(Apply(f.planner_from_costmap, c));
  snap->cell_size = cm.resolution();
  snap->cell_angle = f.planner_from_costmap.theta();
}

// One planning cycle: the localized state, the local goal and (with
// perception) the perceived obstacles to the planner, its command and
// diagnostics into `s`; with `snap`, what it saw
// (PerceptionSnapshot).
Status Plan(LocalPlanner* planner, Rig* rig, PathFollower* follower,
            double phase_radius, TraceSample* s,
            PerceptionSnapshot* snap = nullptr) {
  PlannerInput in;
  in.time = s->t;
  const Frames f = Localize(rig, follower, &in);
  const Pose2 believed = Compose(f.map_from_costmap, f.costmap_pose);
  s->localization_error =
      std::hypot(believed.x() - s->pose.x(), believed.y() - s->pose.y());
  s->obstacles_seen = rig->world_obstacles;
  if (rig->perception) {
    const auto p0 = std::chrono::steady_clock::now();
    rig->perception->Sense(s->t, rig->robot.state().pose, f.costmap_pose,
                           f.map_from_costmap);
    in.obstacles = std::string(planner->name()) == "dwa"
                       ? rig->perception->ForDwa(f.planner_from_costmap)
                       : rig->perception->ForTeb(f.planner_from_costmap,
                                                 in.state.pose, s->t);
    s->obstacles_seen = static_cast<int>(in.obstacles->size());
    s->perception_ms = std::chrono::duration<double, std::milli>(
                           std::chrono::steady_clock::now() - p0)
                           .count();
  }
  if (snap)
    TakeSnapshot(*rig, f, *s, in.obstacles ? &*in.obstacles : nullptr,
                 rig->obstacles, snap);
  const auto t0 = std::chrono::steady_clock::now();
  StatusOr<PlannerOutput> out = planner->Compute(in);
  s->planning_ms = std::chrono::duration<double, std::milli>(
                       std::chrono::steady_clock::now() - t0)
                       .count();
  if (!out.ok()) return out.status();
  const SimulationOptions& sim = rig->sim;
  s->latency = sim.command_latency;
  if (sim.measured_latency)
    s->latency += sim.latency_scale * 1e-3 * s->planning_ms;
  // At most 10^4 periods (the queue of pending commands stays bounded).
  s->latency = std::min(s->latency, 1e4 * sim.control_period);
  s->command = out->command;
  s->plan_ok = out->ok;
  s->plan_status = out->status;
  s->plan_poses = static_cast<int>(out->plan.size());
  s->plan_iterations = out->iterations;
  s->plan_clearance_excess = out->clearance_excess_at_poses;
  s->recovery = out->recovery;
  s->phase = PhaseOf(s->command, phase_radius);
  return Status();
}

}  // namespace

StatusOr<RunResult> Simulate(const Scenario& scenario,
                             const std::string& planner, int64_t seed) {
  StatusOr<std::unique_ptr<LocalPlanner>> made =
      MakeLocalPlanner(planner, scenario.problem);
  if (!made.ok()) return made.status();
  return Simulate(scenario, made->get(), seed);
}

StatusOr<RunResult> Simulate(
    const Scenario& scenario, LocalPlanner* planner, int64_t seed,
    const std::function<void(const TraceSample&)>& on_cycle) {
  SimulateOptions options;
  options.on_cycle = on_cycle;
  return Simulate(scenario, planner, seed, options);
}

StatusOr<RunResult> Simulate(const Scenario& scenario, LocalPlanner* planner,
                             int64_t seed, const SimulateOptions& options) {
  const std::function<void(const TraceSample&)>& on_cycle = options.on_cycle;
  std::vector<int> snap_cycles = options.snapshot_cycles;
  std::sort(snap_cycles.begin(), snap_cycles.end());
  snap_cycles.erase(std::unique(snap_cycles.begin(), snap_cycles.end()),
                    snap_cycles.end());
  const Problem& world = scenario.problem;
  const SimulationOptions& sim = world.config.simulation;
  StatusOr<std::unique_ptr<Rig>> rig = MakeRig(world, seed, planner);
  if (!rig.ok()) return rig.status();
  const std::shared_ptr<const CollisionScene>& scene = (*rig)->scene;
  const Footprint& footprint = (*rig)->footprint;
  SimRobot& robot = (*rig)->robot;
  PathFollower follower(
      scenario.global_path, world.goal, sim.lookahead,
      world.config.trajectory.global_plan_prune_distance,
      world.config.trajectory.global_plan_overwrite_orientation);

  RunResult run;
  run.planner = planner->name();
  run.seed = seed;
  RunMetrics& m = run.metrics;
  const Pose2 goal = world.goal.pose;
  const int max_cycles =
      static_cast<int>(std::ceil(sim.max_time / sim.control_period - 1e-9));
  bool in_collision = false;
  std::vector<double> plan_ms;
  double min_clearance = std::numeric_limits<double>::infinity();
  for (int cycle = 0;; ++cycle) {
    const double t = cycle * sim.control_period;
    TraceSample s = Observe(robot.state(), t, scene.get(), footprint);
    min_clearance = std::min(min_clearance, s.clearance);
    if (cycle > 0) {
      m.path_length += std::hypot(s.pose.x() - run.trace.back().pose.x(),
                                  s.pose.y() - run.trace.back().pose.y());
    }
    const bool colliding = s.clearance < 0.0;
    if (colliding && !in_collision) ++m.collisions;
    in_collision = colliding;
    m.time = t;
    if (colliding && sim.stop_on_collision) {
      m.outcome = Outcome::kCollision;
    } else if (AtGoal(s, goal, world.config, follower)) {
      m.outcome = Outcome::kReached;
      m.reached = m.collisions == 0;
      if (!m.reached) m.outcome = Outcome::kCollision;
    } else if (cycle >= max_cycles) {
      m.outcome = m.collisions > 0 ? Outcome::kCollision : Outcome::kTimeout;
    } else {
      // Plan and execute.
      PerceptionSnapshot* snap = nullptr;
      if (std::binary_search(snap_cycles.begin(), snap_cycles.end(), cycle)) {
        run.snapshots.emplace_back();
        snap = &run.snapshots.back();
        snap->cycle = cycle;
      }
      if (Status st =
              Plan(planner, rig->get(), &follower, sim.phase_radius, &s, snap);
          !st.ok())
        return st;
      if (!s.plan_ok) ++m.failed_plans;
      plan_ms.push_back(s.planning_ms);
      run.trace.push_back(s);
      if (on_cycle) on_cycle(run.trace.back());
      (*rig)->Step(s.command, s.latency, t, t + sim.control_period);
      ++m.cycles;
      continue;
    }
    // The final state: no command of its own (drawn with the last one).
    s.has_command = false;
    if (!run.trace.empty()) {
      s.command = run.trace.back().command;
      s.phase = run.trace.back().phase;
    }
    run.trace.push_back(s);
    break;
  }
  const Pose2& end = run.trace.back().pose;
  m.end_position_error = std::hypot(goal.x() - end.x(), goal.y() - end.y());
  m.end_heading_error = std::abs(NormalizeAngle(goal.theta() - end.theta()));
  if (scene) m.min_clearance = min_clearance;
  m.plan_ms = TimesOf(plan_ms);
  const VariationSamples var = CommandVariation(run.trace);
  for (int k = 0; k < kVariationSeriesCount; ++k)
    m.variation[k] = Stats(var[k]);
  return run;
}

StatusOr<LoopStats> SimulateLoop(
    const Scenario& scenario, LocalPlanner* planner, int64_t seed, int cycles,
    const std::function<void(int, const TraceSample&)>& on_cycle) {
  const Problem& world = scenario.problem;
  const SimulationOptions& sim = world.config.simulation;
  StatusOr<std::unique_ptr<Rig>> rig = MakeRig(world, seed, planner);
  if (!rig.ok()) return rig.status();
  const std::shared_ptr<const CollisionScene>& scene = (*rig)->scene;
  const Footprint& footprint = (*rig)->footprint;
  SimRobot& robot = (*rig)->robot;
  // Leg k drives to ends[k % 2] along paths[k % 2].
  GoalState back;
  back.pose = Pose2(world.start.pose.x(), world.start.pose.y(),
                    NormalizeAngle(world.start.pose.theta() + kPi));
  const GoalState ends[2] = {world.goal, back};
  std::vector<Vec2> paths[2] = {scenario.global_path, scenario.global_path};
  std::reverse(paths[1].begin(), paths[1].end());
  const TrajectoryOptions& tr = world.config.trajectory;
  auto follower = std::make_unique<PathFollower>(
      paths[0], ends[0], sim.lookahead, tr.global_plan_prune_distance,
      tr.global_plan_overwrite_orientation);
  LoopStats stats;
  bool in_collision = false;
  for (int cycle = 0; cycle < cycles; ++cycle) {
    const double t = cycle * sim.control_period;
    TraceSample s = Observe(robot.state(), t, scene.get(), footprint);
    const bool colliding = s.clearance < 0.0;
    if (colliding && !in_collision) ++stats.collisions;
    in_collision = colliding;
    if (AtGoal(s, ends[stats.legs % 2].pose, world.config, *follower)) {
      ++stats.legs;
      follower = std::make_unique<PathFollower>(
          paths[stats.legs % 2], ends[stats.legs % 2], sim.lookahead,
          tr.global_plan_prune_distance, tr.global_plan_overwrite_orientation);
    }
    if (Status st =
            Plan(planner, rig->get(), follower.get(), sim.phase_radius, &s);
        !st.ok())
      return st;
    if (!s.plan_ok) ++stats.failed_plans;
    if (on_cycle) on_cycle(cycle, s);
    (*rig)->Step(s.command, s.latency, t, t + sim.control_period);
    ++stats.cycles;
  }
  return stats;
}

}  // namespace tebvs
