// Structure-aware property test over valid problems (issue 14): random robots
// (all three kinematics), footprints of every type, obstacles of every type
// (some moving), maps, via-points and options within their ranges, planned
// with both methods. For every plan: the call returns a result (never an
// error for a problem that passed ValidateProblem), nothing in it is NaN, the
// time budget is kept (loosely: this detects a hang, it is not a speed test),
// and the reported violations, min_clearance and feasibility equal those
// recomputed from the returned trajectory alone.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "admm/admm.h"
#include "collision/association.h"
#include "collision/scene.h"
#include "core/footprint.h"
#include "core/trajectory.h"
#include "core/validate.h"
#include "teb/violations.h"

namespace tebvs {
namespace {

class Random {
 public:
  explicit Random(uint64_t seed) : gen_(seed) {}
  double U(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen_);
  }
  double LogU(double lo, double hi) {
    return std::exp(U(std::log(lo), std::log(hi)));
  }
  int I(int lo, int hi) {
    return std::uniform_int_distribution<int>(lo, hi)(gen_);
  }
  bool B(double p = 0.5) { return U(0, 1) < p; }

 private:
  std::mt19937_64 gen_;
};

// A convex polygon: a regular n-gon of radius r, stretched, turned, moved.
std::vector<Vec2> Polygon(Random& g, Vec2 c, double r) {
  const int n = g.I(3, 8);
  const double a0 = g.U(0, 2 * M_PI), sx = g.U(0.5, 1.5);
  std::vector<Vec2> v;
  for (int k = 0; k < n; ++k) {
    const double a = a0 + 2 * M_PI * k / n;
    v.push_back({c.x + sx * r * std::cos(a), c.y + r * std::sin(a)});
  }
  return v;
}

FootprintSpec RandomFootprint(Random& g) {
  FootprintSpec f;
  switch (g.I(0, 4)) {
    case 0:
      f.type = FootprintSpec::Type::kPoint;
      break;
    case 1:
      f.type = FootprintSpec::Type::kCircle;
      f.radius = g.U(0.05, 0.5);
      break;
    case 2:
      f.type = FootprintSpec::Type::kTwoCircles;
      f.front_offset = g.U(0.0, 0.4);
      f.front_radius = g.U(0.05, 0.3);
      f.rear_offset = g.U(0.0, 0.3);
      f.rear_radius = g.U(0.05, 0.3);
      break;
    case 3:
      f.type = FootprintSpec::Type::kLine;
      f.line_start = {-g.U(0.05, 0.4), 0};
      f.line_end = {g.U(0.05, 0.4), 0};
      break;
    default:
      f.type = FootprintSpec::Type::kPolygon;
      f.vertices = Polygon(g, {0, 0}, g.U(0.1, 0.5));
      break;
  }
  return f;
}

Problem RandomProblem(Random& g) {
  Problem p;
  RobotOptions& r = p.config.robot;
  r.kinematics = static_cast<Kinematics>(g.I(0, 2));
  r.max_vel_x = g.U(0.1, 2.0);
  r.max_vel_x_backwards = g.U(0.05, 1.0);
  r.max_vel_theta = g.U(0.2, 3.0);
  r.acc_lim_x = g.U(0.1, 3.0);
  r.acc_lim_theta = g.U(0.2, 4.0);
  if (r.kinematics == Kinematics::kCarLike) {
    r.min_turning_radius = g.U(0.2, 2.0);
    r.wheelbase = g.U(0.2, 1.0);
  }
  if (r.kinematics == Kinematics::kOmni) {
    r.max_vel_y = g.U(0.1, 1.0);
    r.acc_lim_y = g.U(0.1, 2.0);
  }
  r.footprint = RandomFootprint(g);
  TrajectoryOptions& t = p.config.trajectory;
  t.dt_ref = g.U(0.1, 0.6);
  t.dt_hysteresis = t.dt_ref * g.U(0.05, 0.3);
  t.max_samples = g.I(20, 300);
  t.min_samples = g.I(3, 10);
  t.detour_search = g.B(0.8);
  OptimizationOptions& o = p.config.optimization;
  o.no_inner_iterations = g.I(1, 8);
  o.no_outer_iterations = g.I(1, 5);
  o.penalty_epsilon = std::min(0.1, 0.5 * r.max_vel_x) * g.U(0, 1);
  o.weight_kinematics_nh = g.LogU(10, 1e4);
  o.weight_obstacle = g.LogU(1, 500);
  o.weight_optimaltime = g.LogU(0.1, 10);
  o.weight_acc_lim_x = g.B(0.1) ? 0.0 : g.LogU(0.1, 10);
  if (g.B(0.3)) o.max_solve_time = g.U(0.002, 0.02);
  p.config.obstacles.min_obstacle_dist = g.U(0.0, 0.5);
  p.config.obstacles.inflation_dist =
      p.config.obstacles.min_obstacle_dist + g.U(0.0, 0.5);
  p.start.pose = Pose2(g.U(-2, 2), g.U(-2, 2), g.U(-M_PI, M_PI));
  p.goal.pose = Pose2(g.U(-6, 6), g.U(-6, 6), g.U(-M_PI, M_PI));
  p.start.v = g.B(0.3) ? g.U(0, r.max_vel_x) : 0.0;
  const int n = g.I(0, 15);
  for (int k = 0; k < n; ++k) {
    Obstacle ob;
    const Vec2 c{g.U(-6, 6), g.U(-6, 6)};
    switch (g.I(0, 3)) {
      case 0:
        ob.type = Obstacle::Type::kPoint;
        ob.position = c;
        break;
      case 1:
        ob.type = Obstacle::Type::kCircle;
        ob.position = c;
        ob.radius = g.U(0.05, 0.6);
        break;
      case 2:
        ob.type = Obstacle::Type::kSegment;
        ob.start = c;
        ob.end = {c.x + g.U(-1, 1), c.y + g.U(0.05, 1)};
        break;
      default:
        ob.type = Obstacle::Type::kPolygon;
        ob.vertices = Polygon(g, c, g.U(0.1, 0.8));
        break;
    }
    if (g.B(0.15)) {
      ob.dynamic = true;
      ob.velocity = {g.U(-0.5, 0.5), g.U(-0.5, 0.5)};
    }
    p.obstacles.push_back(ob);
  }
  if (g.B(0.15)) {
    MapSpec m;
    m.resolution = g.U(0.05, 0.3);
    m.origin = {g.U(-8, -6), g.U(-8, -6)};
    m.width = m.height = static_cast<int>(std::ceil(14 / m.resolution));
    m.data.assign(static_cast<size_t>(m.width) * m.height, 0);
    for (int k = 0; k < 20; ++k)
      m.data[g.I(0, static_cast<int>(m.data.size()) - 1)] = 100;
    p.map = m;
  }
  if (g.B(0.2)) p.via_points = {{g.U(-4, 4), g.U(-4, 4)}};
  p.method = g.B() ? Method::kTeb : Method::kTebVs;
  return p;
}

// The band the returned trajectory describes.
Band BandOf(const Result& r) {
  Band b;
  for (size_t i = 0; i < r.trajectory.size(); ++i) {
    const TrajectoryPoint& q = r.trajectory[i];
    b.poses().push_back(Pose2(q.x, q.y, q.theta));
    if (i > 0) b.dts().push_back(q.t - r.trajectory[i - 1].t);
  }
  return b;
}

bool AllFinite(const Result& r) {
  bool ok = std::isfinite(r.command.v) && std::isfinite(r.command.omega) &&
            std::isfinite(r.command.vy) && std::isfinite(r.duration);
  for (const TrajectoryPoint& q : r.trajectory)
    ok = ok && std::isfinite(q.t) && std::isfinite(q.x) && std::isfinite(q.y) &&
         std::isfinite(q.theta) && std::isfinite(q.v) && std::isfinite(q.vy) &&
         std::isfinite(q.omega);
  const Violations& v = r.violations;
  for (double x :
       {v.velocity, v.angular_velocity, v.acceleration, v.angular_acceleration,
        v.kinematics, v.clearance, v.clearance_at_poses, v.turning_radius})
    ok = ok && std::isfinite(x);
  return ok && (!r.min_clearance || std::isfinite(*r.min_clearance));
}

constexpr int kProblems = 1000;

TEST(Property, RandomValidProblemsPlanSoundly) {
  Random g(20261215);
  int planned = 0, with_obstacles = 0, budgeted = 0, failed = 0;
  for (int k = 0; k < kProblems; ++k) {
    Problem p = RandomProblem(g);
    ASSERT_TRUE(ValidateProblem(p).ok())
        << k << ": " << ValidateProblem(p).message();
    StatusOr<Result> r = MakePlanner().Plan(p);
    ASSERT_TRUE(r.ok()) << k << ": " << r.status().message();
    ++planned;
    if (r->status == PlanStatus::kFailed) {
      ++failed;
      continue;  // a failed plan's band is not meant to be driven
    }
    EXPECT_TRUE(AllFinite(*r)) << k;
    const double budget = p.config.optimization.max_solve_time;
    if (budget > 0) {
      ++budgeted;
      // A hang detector, not a speed test: the budget plus a generous
      // allowance for the work after it on a shared machine.
      EXPECT_LT(r->stats.solve_time_ms, 1e3 * budget + 500.0) << k;
    }
    const Band band = BandOf(*r);
    ASSERT_EQ(band.num_poses(), r->stats.poses) << k;
    const Violations v = ComputeViolations(band, p);
    EXPECT_NEAR(v.velocity, r->violations.velocity, 1e-6) << k;
    EXPECT_NEAR(v.angular_velocity, r->violations.angular_velocity, 1e-6) << k;
    EXPECT_NEAR(v.acceleration, r->violations.acceleration, 1e-6) << k;
    EXPECT_NEAR(v.angular_acceleration, r->violations.angular_acceleration,
                1e-6)
        << k;
    EXPECT_NEAR(v.kinematics, r->violations.kinematics, 1e-6) << k;
    EXPECT_NEAR(v.turning_radius, r->violations.turning_radius, 1e-6) << k;
    StatusOr<std::shared_ptr<const CollisionScene>> scene =
        CollisionScene::BuildIfAny(p);
    ASSERT_TRUE(scene.ok());
    if (!*scene || (*scene)->empty()) {
      EXPECT_FALSE(r->min_clearance.has_value()) << k;
      EXPECT_TRUE(r->feasible) << k;
      continue;
    }
    ++with_obstacles;
    const BandClearance c =
        CheckBand(**scene, Footprint::From(p.config.robot.footprint), band,
                  p.config.trajectory.feasibility_check_no_poses);
    ASSERT_TRUE(r->min_clearance.has_value()) << k;
    bool partial = false;  // max_solve_time cut the check beyond the region
    for (const std::string& w : r->warnings)
      partial = partial || w.find("checked only in part") != std::string::npos;
    if (partial) {
      // A subset of the samples: its minimum is no lower than the whole's.
      EXPECT_GE(*r->min_clearance, c.min_clearance - 1e-9) << k;
      if (!r->feasible) {
        EXPECT_TRUE(c.collides) << k;
      }
      continue;
    }
    EXPECT_NEAR(*r->min_clearance, c.min_clearance, 1e-9) << k;
    EXPECT_EQ(r->feasible, !c.collides) << k;
    EXPECT_NEAR(r->violations.clearance_at_poses,
                std::max(0.0, p.config.obstacles.min_obstacle_dist -
                                  c.min_clearance_at_poses),
                1e-9)
        << k;
  }
  // The count docs/design.md reports, and that the mix covers what it says.
  RecordProperty("plans", planned);
  EXPECT_EQ(planned, kProblems);
  EXPECT_GT(with_obstacles, kProblems / 2);
  EXPECT_GT(budgeted, kProblems / 5);
  EXPECT_LT(failed, kProblems / 10);
  std::printf(
      "property: %d plans, %d with obstacles, %d under a budget, %d failed\n",
      planned, with_obstacles, budgeted, failed);
}

}  // namespace
}  // namespace tebvs
