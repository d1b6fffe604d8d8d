#include "teb/recovery.h"

#include <algorithm>
#include <cmath>

#include "collision/scene.h"
#include "core/footprint.h"
#include "teb/detour.h"

namespace tebvs {

std::string RecoveryActionsName(int actions) {
  static constexpr const char* kNames[] = {"clear_goal",  "shrink_horizon",
                                           "fresh_band",  "back_off",
                                           "oscillation", "detour"};
  std::string out;
  for (int i = 0; i < 6; ++i) {
    if ((actions & (1 << i)) == 0) continue;
    if (!out.empty()) out += '+';
    out += kNames[i];
  }
  return out;
}

double PathLength(const std::vector<Vec2>& path) {
  double s = 0.0;
  for (size_t i = 1; i < path.size(); ++i)
    s += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  return s;
}

std::vector<Vec2> CutPath(const std::vector<Vec2>& path, double s,
                          double* heading) {
  std::vector<Vec2> out;
  if (path.empty()) return out;
  out.push_back(path[0]);
  double at = 0.0;
  double dir = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], b = path[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len > 0.0) dir = std::atan2(b.y - a.y, b.x - a.x);
    if (at + len >= s) {
      const double u = len > 0.0 ? std::clamp((s - at) / len, 0.0, 1.0) : 1.0;
      out.push_back({a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)});
      if (heading != nullptr) *heading = dir;
      return out;
    }
    out.push_back(b);
    at += len;
  }
  if (heading != nullptr) *heading = dir;
  return out;
}

std::vector<Vec2> ViaPointsAlong(const std::vector<Vec2>& path,
                                 double separation) {
  std::vector<Vec2> out;
  if (!(separation > 0.0) || path.size() < 2) return out;
  const double total = PathLength(path);
  // Bounded like the problem's via-points (ProblemLimits).
  for (double s = separation; s < total - 1e-9 && out.size() < 1000;
       s += separation) {
    out.push_back(CutPath(path, s, nullptr).back());
  }
  return out;
}

namespace {
// FarthestClearPoint's sampling of the sweep: a circle at 0.45 m/s moves
// 4.5 cm between two samples.
constexpr double kSweepStep = 0.1;  // s
constexpr double kMaxSweepSteps = 1000;

// Whether `footprint` at `pose` clears `scene` by `min_dist` at `time` and,
// with `sweep` > 0, at every kSweepStep (at most kMaxSweepSteps) until
// time + sweep.
bool ClearThroughout(const CollisionScene& scene, const Footprint& footprint,
                     const Pose2& pose, double min_dist, double time,
                     double sweep) {
  const int times = sweep > 0.0
                        ? static_cast<int>(std::min(
                              std::ceil(sweep / kSweepStep), kMaxSweepSteps))
                        : 0;
  for (int j = 0; j <= times; ++j) {
    const double at = times > 0 ? time + sweep * j / times : time;
    if (scene.Clearance(footprint, pose, at).distance < min_dist) return false;
  }
  return true;
}
}  // namespace

std::optional<double> FarthestClearPoint(const CollisionScene& scene,
                                         const FootprintSpec& footprint_spec,
                                         const std::vector<Vec2>& path,
                                         double min_dist, double time,
                                         double step, double sweep) {
  const double total = PathLength(path);
  if (path.size() < 2 || !(total > 0.0) || !(step > 0.0)) return std::nullopt;
  const Footprint footprint = Footprint::From(footprint_spec);
  const int n = static_cast<int>(std::min(std::ceil(total / step), 1e5));
  for (int k = n; k >= 1; --k) {
    const double s = std::min(total, k * step);
    double heading = 0.0;
    const Vec2 p = CutPath(path, s, &heading).back();
    if (ClearThroughout(scene, footprint, Pose2(p.x, p.y, heading), min_dist,
                        time, sweep))
      return s;
  }
  return std::nullopt;
}

bool PlanDiverged(const Result& result, const RecoveryOptions& options) {
  if (!options.divergence_detection_enable) return false;
  double cost = 0.0;
  for (const auto& [family, c] : result.stats.cost) cost += c;
  // g2o's chi2 is the sum of squared residuals, twice Ceres's cost.
  return 2.0 * cost > options.divergence_detection_max_chi_squared;
}

void OscillationDetector::Add(double time, double v, double omega,
                              const RobotOptions& robot,
                              const RecoveryOptions& options) {
  // teb_local_planner normalizes by the limits; a car-like robot's angular
  // limit is at least what its turning radius allows at full speed.
  const double v_max = v >= 0 ? robot.max_vel_x : robot.max_vel_x_backwards;
  double omega_max = robot.max_vel_theta;
  if (robot.min_turning_radius > 0 && v_max > 0)
    omega_max = std::max(omega_max, v_max / robot.min_turning_radius);
  if (v_max > 0) v /= v_max;
  if (omega_max > 0) omega /= omega_max;
  samples_.push_back({time, v, omega});
  const double span = options.oscillation_filter_duration;
  while (!samples_.empty() && samples_.front().t <= time - span)
    samples_.pop_front();
  oscillating_ = false;
  if (samples_.empty() || time - samples_.front().t < 0.5 * span) return;
  double v_mean = 0.0, omega_mean = 0.0;
  int crossings = 0;
  auto sign = [](double x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); };
  for (size_t i = 0; i < samples_.size(); ++i) {
    v_mean += samples_[i].v;
    omega_mean += samples_[i].omega;
    if (i > 0 && sign(samples_[i].omega) != sign(samples_[i - 1].omega))
      ++crossings;
  }
  v_mean /= samples_.size();
  omega_mean /= samples_.size();
  oscillating_ = std::abs(v_mean) < options.oscillation_v_eps &&
                 std::abs(omega_mean) < options.oscillation_omega_eps &&
                 crossings > 1;
}

void PlanSupervisor::Reset() { *this = PlanSupervisor(); }

namespace {

// Whether the footprint clears `scene` along the straight way from `from`
// `distance` metres backwards (heading kept), at `time`.
bool BackClear(const CollisionScene& scene, const Footprint& footprint,
               const Pose2& from, double distance, double time) {
  // At most 1e5 checks (a back_off_distance of up to 1e9 m would overflow
  // the count).
  const int n =
      static_cast<int>(std::clamp(std::ceil(distance / 0.05), 1.0, 1e5));
  for (int k = 1; k <= n; ++k) {
    const double d = distance * k / n;
    const Pose2 p(from.x() - d * std::cos(from.theta()),
                  from.y() - d * std::sin(from.theta()), from.theta());
    if (scene.Clearance(footprint, p, time).distance <= 0.0) return false;
  }
  return true;
}

// The window with each leg a static obstacle blocks routed round it, keeping
// as close to min_obstacle_dist as the ends allow.
std::vector<Vec2> ClearDetour(const CollisionScene& scene,
                              const Footprint& footprint,
                              const std::vector<Vec2>& path, double time,
                              const PlannerConfig& cfg) {
  DetourOptions d;
  d.resolution = cfg.trajectory.detour_resolution;
  d.margin = cfg.trajectory.detour_margin;
  const double inscribed = InscribedRadius(footprint);
  // A centre closer than this to an obstacle leaves the footprint less than
  // min_obstacle_dist: the ends must be outside it, or there is no path.
  double ends = std::numeric_limits<double>::infinity();
  for (const Vec2& p : {path.front(), path.back()}) {
    const double c =
        scene.Clearance(footprint, Pose2(p.x, p.y, 0.0), time).distance;
    ends = std::min(ends, c + inscribed);
  }
  d.blocked =
      std::clamp(footprint.bounding_radius + cfg.obstacles.min_obstacle_dist,
                 inscribed, std::max(inscribed, ends - 1e-3));
  d.wanted = std::max(d.blocked, footprint.bounding_radius +
                                     cfg.obstacles.min_obstacle_dist +
                                     cfg.obstacles.inflation_dist * 0.5);
  return RouteAround(scene, path, d);
}

}  // namespace

// The scene holds the moving obstacles where they are at window.time (the
// caller moves them there, and the band predicts them from there): its
// time 0. Queried at window.time instead, they were predicted a second
// window.time ahead (examples/crossing_scenario.json at 2.5 s: the crossing
// circle where it would be at 5 s cut the local goal short).
constexpr double kSceneNow = 0.0;

namespace {
// Whether `scene` has a moving obstacle.
bool AnyMoving(const CollisionScene& scene) {
  for (int k = 0; k < scene.size(); ++k) {
    if (scene.obstacle(k).dynamic) return true;
  }
  return false;
}
}  // namespace

PlanSupervisor::Prepared PlanSupervisor::Prepare(const PlanWindow& window,
                                                 const CollisionScene* scene,
                                                 Problem* problem) {
  const PlannerConfig& cfg = problem->config;
  const RecoveryOptions& rc = cfg.recovery;
  Prepared out;
  measured_omega_ = window.state.omega;
  problem->start = window.state;
  problem->goal = window.goal;
  std::vector<Vec2> path = window.path;
  if (path.size() < 2)
    path = {window.state.pose.position(), window.goal.pose.position()};
  path.front() = window.state.pose.position();
  const std::vector<Vec2> whole = path;  // the window before any cut
  const bool empty_scene = scene == nullptr || scene->empty();
  const Footprint footprint = Footprint::From(cfg.robot.footprint);

  // Backing off: the command, no plan.
  if (window.time < back_off_until_) {
    out.actions |= kRecoveryBackOff;
    out.command = back_off_command_;
    problem->initial_path = path;
    return out;
  }
  if (rc.back_off_after > 0 && infeasible_in_row_ >= rc.back_off_after &&
      !empty_scene) {
    const double speed =
        std::min(cfg.robot.max_vel_x_backwards, cfg.robot.max_vel_x);
    infeasible_in_row_ = 0;
    if (speed > 0 && rc.back_off_distance > 0 &&
        BackClear(*scene, footprint, window.state.pose, rc.back_off_distance,
                  kSceneNow)) {
      back_off_command_ = VelocityCommand(-speed, 0.0, 0.0);
      back_off_until_ = window.time + rc.back_off_distance / speed;
      out.actions |= kRecoveryBackOff;
      out.command = back_off_command_;
      out.fresh_band = true;
      problem->initial_path = path;
      return out;
    }
  }

  bool moved = false;  // the goal is not the window's end any more
  double heading = window.goal.pose.theta();
  // The shrinking horizon (teb_local_planner: not once the goal is the
  // final one, its orientation could change).
  if (rc.shrink_horizon_backup && !window.final_goal &&
      (infeasible_in_row_ > 0 ||
       window.time - last_infeasible_ < rc.shrink_horizon_min_duration)) {
    const double total = PathLength(path);
    if (total > 0) {
      path = CutPath(path, 0.5 * total, &heading);
      moved = true;
      out.actions |= kRecoveryShrinkHorizon;
    }
  }
  // A shrunk horizon's local goal is where the robot is to stop and wait, and
  // no obstacle term acts on a band's goal pose (nor are the stamps
  // differentiated): with moving obstacles it must stay clear of where they
  // will be, not only of where they are. So the cut point is checked from
  // now until the robot could have driven the whole window at max_vel_x.
  // Checked only now, a crossing circle's lane held the shrunk goal of
  // examples/crossing_scenario.json (seed 10 at 1.4-1.9 s: 0.07-0.29 m inside
  // min_obstacle_dist when the band got there, three plans infeasible).
  // Sweeping every local goal, not only a shrunk one, left more TEB-VS plans
  // inside there (34 of 20 seeds' 2700 instead of 8; docs/design.md).
  double sweep =
      moved && !empty_scene && cfg.robot.max_vel_x > 0 && AnyMoving(*scene)
          ? PathLength(whole) / cfg.robot.max_vel_x
          : 0.0;
  // Waiting is a way out only when the robot's own place is out of the
  // obstacles' way too: one that comes at the robot (head-on,
  // examples/homotopy_closing_scenario.json) reaches every stop point, and
  // cutting the goal short in front of it left TEB-VS 0.124 m from it instead
  // of 0.188 (10 seeds). The band has to dodge it, with the goal checked now.
  // (Against the robot's clearance now where that is less: a static wall
  // close by, or a start already inside, does not turn the sweep off.)
  if (sweep > 0) {
    const double here =
        scene->Clearance(footprint, window.state.pose, kSceneNow).distance;
    if (!ClearThroughout(*scene, footprint, window.state.pose,
                         std::min(cfg.obstacles.min_obstacle_dist, here),
                         kSceneNow, sweep))
      sweep = 0.0;
  }
  // `p` cut at its farthest point the footprint clears (`heading_there`: the
  // path's direction there): true when it was cut; `any` tells whether some
  // point is clear (none: `p` unchanged).
  // With `swept`, the farthest point clear throughout the sweep, or if none
  // is, the farthest clear now (a goal inside a static obstacle is never
  // kept for want of a point that stays clear of a moving one).
  auto cut_clear = [&](std::vector<Vec2>* p, double* heading_there, bool* any,
                       bool swept) {
    const double step = std::max(0.02, cfg.trajectory.detour_resolution);
    std::optional<double> s;
    if (swept && sweep > 0) {
      s = FarthestClearPoint(*scene, cfg.robot.footprint, *p,
                             cfg.obstacles.min_obstacle_dist, kSceneNow, step,
                             sweep);
    }
    if (!s) {
      s = FarthestClearPoint(*scene, cfg.robot.footprint, *p,
                             cfg.obstacles.min_obstacle_dist, kSceneNow, step,
                             0.0);
    }
    *any = s.has_value();
    if (!s || *s >= PathLength(*p) - 1e-9) return false;
    *p = CutPath(*p, *s, heading_there);
    return true;
  };
  // The local goal clear of obstacles.
  bool any_clear = false;
  if (rc.clear_local_goal && !window.final_goal && !empty_scene &&
      cut_clear(&path, &heading, &any_clear, true)) {
    moved = true;
    out.actions |= kRecoveryClearGoal;
  }
  // Stuck in front of a blockage: oscillating while the window is cut short
  // (the shrinking horizon, or a local goal moved back to the clear point in
  // front of an obstacle), the robot dithers at that local goal for as long
  // as the global path runs through the blockage (a gap narrower than the
  // footprint: examples/blocked_gap_scenario.json). teb_local_planner leaves
  // this to move_base's global planner. Here the whole window's farthest
  // clear point becomes the local goal and the way to it is routed round the
  // static obstacles by the detour search, with a fresh band along it when
  // the oscillation is first detected.
  if (rc.oscillation_detour && preferred_rotation_ != 0 && moved &&
      !empty_scene) {
    std::vector<Vec2> full = whole;
    double far_heading = window.goal.pose.theta();
    cut_clear(&full, &far_heading, &any_clear, false);
    std::vector<Vec2> routed =
        any_clear ? ClearDetour(*scene, footprint, full, kSceneNow, cfg) : full;
    // Only when the detour search found a way round a blockage.
    if (routed.size() > full.size()) {
      path = std::move(routed);
      heading = far_heading;
      out.actions |= kRecoveryDetour;
      if (!detour_started_) {
        out.fresh_band = true;
        out.actions |= kRecoveryFreshBand;
        detour_started_ = true;
      }
    }
  }
  if (moved) {
    problem->goal.pose = Pose2(path.back().x, path.back().y, heading);
    problem->goal.v = 0.0;
  }
  // A fresh band along a clear detour.
  if (rc.fresh_band_after > 0 && infeasible_in_row_ > 0 &&
      infeasible_in_row_ % rc.fresh_band_after == 0 && !empty_scene) {
    path = ClearDetour(*scene, footprint, path, kSceneNow, cfg);
    out.fresh_band = true;
    out.actions |= kRecoveryFreshBand;
  }
  // The oscillation recovery's preferred side, applied as teb_local_planner
  // does: through the weight_prefer_rotdir term on the first segments
  // (the caller sets optimization.prefer_rotdir). Starting a fresh band
  // towards that side as well turned a robot waiting for a crossing obstacle
  // away from its path (examples/crossing_scenario.json: two of ten runs
  // 27 s instead of 14.5).
  if (preferred_rotation_ != 0) {
    out.preferred_rotation = preferred_rotation_;
    out.actions |= kRecoveryOscillation;
  }
  problem->via_points =
      ViaPointsAlong(path, cfg.trajectory.global_plan_viapoint_sep);
  // No window given and still the straight line: none, as given.
  if (window.path.size() < 2 && path.size() == 2) path.clear();
  problem->initial_path = std::move(path);
  return out;
}

void PlanSupervisor::Record(bool usable, const VelocityCommand& sent,
                            double time, const PlannerConfig& config) {
  if (time < back_off_until_) {
    // Backing off is no plan: the counters stay.
  } else if (usable) {
    infeasible_in_row_ = 0;
  } else {
    ++infeasible_in_row_;
    last_infeasible_ = time;
  }
  const RecoveryOptions& rc = config.recovery;
  if (!rc.oscillation_recovery) return;
  detector_.Add(time, sent.v, sent.omega, config.robot, rc);
  const bool recently =
      time - last_oscillation_ < rc.oscillation_recovery_min_duration;
  if (detector_.oscillating()) {
    if (!recently) {
      // teb_local_planner: the current turning direction (the measured
      // velocity), left when positive.
      preferred_rotation_ = measured_omega_ > 0 ? 1 : -1;
      detour_started_ = false;  // a new oscillation gets its own fresh band
    }
    last_oscillation_ = time;
  } else if (!recently && preferred_rotation_ != 0) {
    preferred_rotation_ = 0;
    detour_started_ = false;
  }
}

}  // namespace tebvs
