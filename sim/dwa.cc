#include "sim/dwa.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "collision/scene.h"
#include "core/geometry.h"

namespace tebvs {
namespace {

// A perceived obstacle as a shape (polygons are the costmap's cells:
// counter-clockwise already).
ConvexShape ShapeOf(const Obstacle& o) {
  switch (o.type) {
    case Obstacle::Type::kPoint:
      return {{o.position}, 0.0};
    case Obstacle::Type::kCircle:
      return {{o.position}, o.radius};
    case Obstacle::Type::kSegment:
      return {{o.start, o.end}, 0.0};
    case Obstacle::Type::kPolygon:
      break;
  }
  return {o.vertices, 0.0};
}

// Clearance beyond which the obstacle cost is taken as 252 exp(-10 * 1.5),
// 8e-5 of its maximum [m].
constexpr double kObstacleCostRange = 1.5;

// The most points a rollout is checked at, whatever sim_granularity says.
constexpr double kMaxRolloutPoints = 10000;

// Pose after driving (v, vy, omega) for time t from `p` (exact arc).
Pose2 Rollout(const Pose2& p, double v, double vy, double w, double t) {
  const double th = p.theta();
  if (std::abs(w) < 1e-9) {
    return Pose2(p.x() + (v * std::cos(th) - vy * std::sin(th)) * t,
                 p.y() + (v * std::sin(th) + vy * std::cos(th)) * t, th);
  }
  const double th1 = th + w * t;
  // Integral of R(theta(s)) (v, vy) ds.
  const double sx = (std::sin(th1) - std::sin(th)) / w;
  const double cx = (std::cos(th) - std::cos(th1)) / w;
  return Pose2(p.x() + v * sx - vy * cx, p.y() + v * cx + vy * sx,
               NormalizeAngle(th1));
}

double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  using geometry_internal::P2;
  return std::sqrt(geometry_internal::SegmentDistance2(
      P2<double>{p.x, p.y}, P2<double>{a.x, a.y}, P2<double>{b.x, b.y}));
}

double PathDistance(const Vec2& p, const std::vector<Vec2>& path) {
  if (path.size() == 1) return std::hypot(p.x - path[0].x, p.y - path[0].y);
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < path.size(); ++i)
    best = std::min(best, SegmentDistance(p, path[i], path[i + 1]));
  return best;
}

// base_local_planner's VelocityIterator: n evenly spaced samples from lo to
// hi inclusive, plus 0 where the window straddles it.
std::vector<double> VelocitySamples(double lo, double hi, int n) {
  if (hi - lo < 1e-12) return {lo};
  n = std::max(2, n);
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    const double v = i + 1 == n ? hi : lo + (hi - lo) * i / (n - 1);
    if (!out.empty() && out.back() < 0 && v > 0) out.push_back(0.0);
    out.push_back(v);
  }
  return out;
}

}  // namespace

DwaPlanner::DwaPlanner(const PlannerConfig& config,
                       std::shared_ptr<const CollisionScene> scene)
    : config_(config),
      scene_(std::move(scene)),
      footprint_(Footprint::From(config.robot.footprint)) {}

StatusOr<PlannerOutput> DwaPlanner::Compute(const PlannerInput& in) {
  const RobotOptions& robot = config_.robot;
  const DwaOptions& dwa = config_.dwa;
  const double dt = config_.simulation.control_period;
  const Pose2& pose = in.state.pose;
  const Vec2 goal = in.goal.pose.position();
  const double goal_dist = std::hypot(goal.x - pose.x(), goal.y - pose.y());
  PlannerOutput out;
  samples_.clear();

  // Latched stop-and-rotate at the final goal.
  if (in.final_goal && goal_dist <= config_.simulation.xy_goal_tolerance)
    latched_ = true;
  if (!in.final_goal) latched_ = false;
  if (latched_) {
    const double dv = robot.acc_lim_x * dt;
    const double v = in.state.v;
    out.command.v = std::abs(v) <= dv ? 0.0 : v - std::copysign(dv, v);
    if (out.command.v == 0.0) {
      const double err = NormalizeAngle(in.goal.pose.theta() - pose.theta());
      const double stop_speed =
          std::sqrt(2.0 * robot.acc_lim_theta * std::abs(err));
      const double speed =
          std::min({robot.max_vel_theta, stop_speed, std::abs(err) / dt});
      const double wd = robot.acc_lim_theta * dt;
      out.command.omega = std::clamp(std::copysign(speed, err),
                                     in.state.omega - wd, in.state.omega + wd);
    }
    return out;
  }

  // The dynamic window.
  const double v_lo = std::max(0.0, in.state.v - robot.acc_lim_x * dt);
  const double v_hi = std::max(
      v_lo, std::min(robot.max_vel_x, in.state.v + robot.acc_lim_x * dt));
  const double w_lo =
      std::max(-robot.max_vel_theta, in.state.omega - robot.acc_lim_theta * dt);
  const double w_hi = std::max(
      w_lo,
      std::min(robot.max_vel_theta, in.state.omega + robot.acc_lim_theta * dt));
  const bool omni = robot.kinematics == Kinematics::kOmni;
  std::vector<double> vys = {0.0};
  if (omni) {
    const double lo =
        std::max(-robot.max_vel_y, in.state.vy - robot.acc_lim_y * dt);
    const double hi = std::max(
        lo, std::min(robot.max_vel_y, in.state.vy + robot.acc_lim_y * dt));
    vys = VelocitySamples(lo, hi, dwa.vy_samples);
  }
  std::vector<Vec2> path = in.path;
  if (path.empty()) path = {pose.position(), goal};
  const bool use_front =
      !(in.final_goal && goal_dist <= dwa.forward_point_distance);
  // dwa_local_planner scores the front point against the goal moved
  // forward_point_distance further along the path's last direction.
  Vec2 front_goal = goal;
  {
    const Vec2 a = path.size() >= 2 ? path[path.size() - 2] : pose.position();
    const double len = std::hypot(goal.x - a.x, goal.y - a.y);
    const double th = len > 1e-9 ? std::atan2(goal.y - a.y, goal.x - a.x)
                                 : in.goal.pose.theta();
    front_goal = {goal.x + dwa.forward_point_distance * std::cos(th),
                  goal.y + dwa.forward_point_distance * std::sin(th)};
  }
  const double check_time = dwa.sim_time + dwa.stop_time_buffer;

  // The obstacles any rollout can reach, found once through the broad phase,
  // each with a bounding circle for a cheap lower bound of its distance.
  struct Candidate {
    ConvexShape shape;
    Vec2 centre;
    double radius = 0.0;
  };
  std::vector<Candidate> near;
  auto add = [&near](ConvexShape shape) {
    Candidate c;
    c.shape = std::move(shape);
    double sx = 0, sy = 0;
    for (const Vec2& v : c.shape.vertices) sx += v.x, sy += v.y;
    c.centre = {sx / c.shape.vertices.size(), sy / c.shape.vertices.size()};
    for (const Vec2& v : c.shape.vertices)
      c.radius =
          std::max(c.radius, std::hypot(v.x - c.centre.x, v.y - c.centre.y));
    c.radius += c.shape.radius;
    near.push_back(std::move(c));
  };
  if (in.obstacles) {
    // Perceived obstacles (the costmap's cells): the scene is not used.
    for (size_t k = 0; k < in.obstacles->size(); ++k) {
      add(ShapeOf((*in.obstacles)[k]));
    }
  } else if (scene_) {
    const double reach =
        std::max(robot.max_vel_x,
                 std::hypot(robot.max_vel_x, robot.max_vel_y)) *
            check_time +
        footprint_.bounding_radius + kObstacleCostRange;
    std::vector<int> ids;
    scene_->Query(pose.x(), pose.y(), reach, in.time, &ids);
    near.reserve(ids.size());
    for (int id : ids) add(scene_->ShapeAt(id, in.time));
  }
  // Exact clearance of the footprint at q, or kObstacleCostRange if larger.
  auto clearance = [&](const Pose2& q) {
    double best = kObstacleCostRange;
    for (const Candidate& c : near) {
      const double bound = std::hypot(q.x() - c.centre.x, q.y() - c.centre.y) -
                           c.radius - footprint_.bounding_radius;
      if (bound >= best) continue;
      best = std::min(best, footprint_.SignedDistanceTo(q.data(), c.shape));
    }
    return best;
  };

  const Sample* best = nullptr;
  for (double v : VelocitySamples(v_lo, v_hi, dwa.vx_samples)) {
    for (double vy : vys) {
      for (double w : VelocitySamples(w_lo, w_hi, dwa.vth_samples)) {
        Sample s;
        s.v = v;
        s.vy = vy;
        s.omega = w;
        if (robot.kinematics == Kinematics::kCarLike &&
            std::abs(w) * robot.min_turning_radius > std::abs(v) + 1e-12) {
          continue;  // tighter than the car can turn
        }
        const double speed = std::hypot(v, vy);
        // At most kMaxRolloutPoints checked points (computed in double: a
        // tiny granularity must not overflow an int).
        const double points =
            std::max({1.0, std::ceil(speed * check_time / dwa.sim_granularity),
                      std::ceil(std::abs(w) * check_time /
                                dwa.angular_sim_granularity)});
        const int n = static_cast<int>(std::min(points, kMaxRolloutPoints));
        double occ = 0.0;
        s.valid = true;
        for (int i = 1; i <= n && !near.empty(); ++i) {
          const Pose2 q = Rollout(pose, v, vy, w, check_time * i / n);
          const double d = clearance(q);
          if (d <= dwa.footprint_padding) {
            s.valid = false;
            break;
          }
          if (check_time * i / n <= dwa.sim_time + 1e-12)
            occ = std::max(occ, 252.0 * std::exp(-dwa.cost_scaling_factor * d));
        }
        if (s.valid) {
          const Pose2 end = Rollout(pose, v, vy, w, dwa.sim_time);
          const Vec2 e = end.position();
          s.cost = 0.5 * dwa.path_distance_bias * PathDistance(e, path) +
                   0.5 * dwa.goal_distance_bias *
                       std::hypot(e.x - goal.x, e.y - goal.y) +
                   dwa.occdist_scale * occ;
          if (use_front) {
            const Vec2 f{
                e.x + dwa.forward_point_distance * std::cos(end.theta()),
                e.y + dwa.forward_point_distance * std::sin(end.theta())};
            s.cost += 0.5 * dwa.path_distance_bias * PathDistance(f, path) +
                      0.5 * dwa.goal_distance_bias *
                          std::hypot(f.x - front_goal.x, f.y - front_goal.y);
          }
        }
        samples_.push_back(s);
      }
    }
  }
  for (const Sample& s : samples_) {
    if (!s.valid) continue;
    if (best == nullptr || s.cost < best->cost - 1e-12 ||
        (s.cost <= best->cost + 1e-12 &&
         std::hypot(s.v, s.vy) > std::hypot(best->v, best->vy))) {
      best = &s;
    }
  }
  if (best == nullptr) {
    out.ok = false;
    out.status = PlanStatus::kInfeasible;
    out.message = "every DWA sample collides";
    return out;
  }
  out.iterations = static_cast<int>(samples_.size());
  out.command.v = best->v;
  out.command.vy = best->vy;
  out.command.omega = best->omega;
  const int n = 10;
  for (int i = 0; i <= n; ++i) {
    const double t = dwa.sim_time * i / n;
    const Pose2 q = Rollout(pose, best->v, best->vy, best->omega, t);
    TrajectoryPoint tp;
    tp.t = t;
    tp.x = q.x();
    tp.y = q.y();
    tp.theta = q.theta();
    tp.v = best->v;
    tp.vy = best->vy;
    tp.omega = best->omega;
    out.plan.push_back(tp);
  }
  return out;
}

}  // namespace tebvs
