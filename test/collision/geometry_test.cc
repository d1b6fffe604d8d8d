// Signed distances of every footprint type against every obstacle type:
// hand-computed values (apart, touching, overlapping, inside), FCL where it is
// exact (spheres, boxes, capsules), a brute-force computation for polygons, and
// derivatives on random poses.
#include "core/geometry.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "ceres/jet.h"
#include "costs/constraint_forms.h"
#include "costs/obstacle.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

FootprintSpec Spec(FootprintSpec::Type t) {
  FootprintSpec f;
  f.type = t;
  f.radius = 0.5;
  f.front_offset = 0.3;
  f.front_radius = 0.2;
  f.rear_offset = -0.3;
  f.rear_radius = 0.2;
  f.line_start = {-0.5, 0};
  f.line_end = {0.5, 0};
  f.vertices = {{-0.2, -0.2}, {0.2, -0.2}, {0.2, 0.2}, {-0.2, 0.2}};
  return f;
}

double D(FootprintSpec::Type t, Pose2 pose, const ConvexShape& obstacle) {
  return Footprint::From(Spec(t)).SignedDistanceTo(pose.data(), obstacle);
}

const ConvexShape kPoint{{{3, 4}}, 0};
const ConvexShape kCircle{{{3, 4}}, 1};
const ConvexShape kSegment{{{1, -1}, {1, 1}}, 0};
const ConvexShape kSquare{{{2, -1}, {3, -1}, {3, 1}, {2, 1}}, 0};
using T = FootprintSpec::Type;

TEST(SignedDistance, PointRobot) {
  const Pose2 o(0, 0, 0);
  EXPECT_NEAR(D(T::kPoint, o, kPoint), 5.0, 1e-12);
  EXPECT_NEAR(D(T::kPoint, o, kCircle), 4.0, 1e-12);
  EXPECT_NEAR(D(T::kPoint, o, kSegment), 1.0, 1e-12);
  EXPECT_NEAR(D(T::kPoint, o, kSquare), 2.0, 1e-12);
  EXPECT_NEAR(D(T::kPoint, Pose2(2.5, 0.2, 0), kSquare), -0.5,
              1e-12);  // inside: depth 0.5
  EXPECT_NEAR(D(T::kPoint, Pose2(2.9, 0.0, 0), kSquare), -0.1, 1e-12);
  EXPECT_NEAR(D(T::kPoint, Pose2(2.0, 0.3, 0), kSquare), 0.0,
              1e-9);  // on the boundary
  EXPECT_NEAR(D(T::kPoint, Pose2(3.0, 4.5, 0), kCircle), -0.5,
              1e-12);  // inside a circle
}

TEST(SignedDistance, CircleRobot) {
  const Pose2 o(0, 0, 0);
  EXPECT_NEAR(D(T::kCircle, o, kPoint), 4.5, 1e-12);
  EXPECT_NEAR(D(T::kCircle, o, kCircle), 3.5, 1e-12);
  EXPECT_NEAR(D(T::kCircle, o, kSegment), 0.5, 1e-12);
  EXPECT_NEAR(D(T::kCircle, Pose2(1.5, 0, 0), kSquare), 0.0,
              1e-12);  // touching
  EXPECT_NEAR(D(T::kCircle, Pose2(1.7, 0, 0), kSquare), -0.2,
              1e-12);  // overlapping
  EXPECT_NEAR(D(T::kCircle, Pose2(2.5, 0, 0), kSquare), -1.0,
              1e-12);  // centre inside
  EXPECT_NEAR(D(T::kCircle, Pose2(1.2, 0, 0), kSegment), -0.3, 1e-12);
}

TEST(SignedDistance, TwoCirclesRobotTakesTheNearerCircle) {
  // Front circle at (0.3, 0) r 0.2: 0.7 - 0.2 from the point (1, 0).
  const ConvexShape p{{{1, 0}}, 0};
  EXPECT_NEAR(D(T::kTwoCircles, Pose2(0, 0, 0), p), 0.5, 1e-12);
  // Turned by pi/2 the circles sit at (0, +-0.3).
  EXPECT_NEAR(D(T::kTwoCircles, Pose2(0, 0, M_PI / 2), p),
              std::hypot(1.0, 0.3) - 0.2, 1e-12);
  EXPECT_NEAR(D(T::kTwoCircles, Pose2(0, 0, M_PI), p), 0.7 - 0.2,
              1e-12);  // rear circle now
  EXPECT_NEAR(D(T::kTwoCircles, Pose2(0.75, 0, 0), p), -0.15, 1e-12);
}

TEST(SignedDistance, LineRobot) {
  const ConvexShape p{{{0, 1}}, 0};
  EXPECT_NEAR(D(T::kLine, Pose2(0, 0, 0), p), 1.0, 1e-12);
  EXPECT_NEAR(D(T::kLine, Pose2(0, 0, M_PI / 2), ConvexShape{{{0.3, 0}}, 0}),
              0.3, 1e-12);
  EXPECT_NEAR(D(T::kLine, Pose2(0, 0, 0), ConvexShape{{{0.8, 0}}, 0}), 0.3,
              1e-12);  // past the end
  // Crossing the segment obstacle x = 1 at its middle: the smallest move apart
  // is 0.3 along x (along y it would be 1).
  EXPECT_NEAR(D(T::kLine, Pose2(1.2, 0, 0), kSegment), -0.3, 1e-12);
  EXPECT_NEAR(D(T::kLine, Pose2(0, 0, 0), kCircle), std::hypot(2.5, 4.0) - 1.0,
              1e-12);
}

TEST(SignedDistance, PolygonRobot) {
  EXPECT_NEAR(D(T::kPolygon, Pose2(0, 0, 0), kSquare), 1.8, 1e-12);
  EXPECT_NEAR(D(T::kPolygon, Pose2(0, 0, M_PI / 4), kSquare),
              2.0 - 0.2 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(D(T::kPolygon, Pose2(1.9, 0, 0), kSquare), -0.1,
              1e-12);  // overlapping
  EXPECT_NEAR(D(T::kPolygon, Pose2(2.5, 0, 0), kSquare), -0.7,
              1e-12);  // inside: 0.5 + 0.2
  EXPECT_NEAR(D(T::kPolygon, Pose2(0.9, 0, 0), kSegment), -0.1,
              1e-12);  // segment inside it
  EXPECT_NEAR(D(T::kPolygon, Pose2(0, 0, 0), kPoint), std::hypot(2.8, 3.8),
              1e-12);
  // The circle's centre is 0.3 below the square: 0.3 - 1.
  EXPECT_NEAR(D(T::kPolygon, Pose2(3, 4.5, 0), kCircle), -0.7, 1e-12);
  EXPECT_NEAR(D(T::kPolygon, Pose2(3, 4.1, 0), kCircle), -1.1,
              1e-12);  // centre 0.1 inside
}

TEST(SignedDistanceWithWitness, HandComputedWitnessPoints) {
  const ConvexShape circle_robot{{{0, 0}}, 0.5};
  DistanceResult r =
      SignedDistanceWithWitness(Pose2(0, 0, 0), circle_robot, kSquare);
  EXPECT_NEAR(r.distance, 1.5, 1e-12);
  EXPECT_NEAR(r.on_robot.x, 0.5, 1e-12);
  EXPECT_NEAR(r.on_obstacle.x, 2.0, 1e-12);
  EXPECT_NEAR(r.normal.x, -1.0, 1e-12);
  r = SignedDistanceWithWitness(Pose2(2.2, 0.1, 0), ConvexShape{{{0, 0}}, 0},
                                kSquare);
  EXPECT_NEAR(r.distance, -0.2, 1e-12);  // inside, 0.2 from the left edge
  EXPECT_NEAR(r.normal.x, -1.0, 1e-12);
  EXPECT_NEAR(r.on_obstacle.x, 2.0, 1e-12);
}

// Witness points lie on the shapes, distance = (on_robot - on_obstacle) .
// normal, and moving the robot by -distance along the normal brings it to
// contact.
TEST(SignedDistanceWithWitness, PropertiesOnRandomPoses) {
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const ConvexShape obstacles[] = {kPoint, kCircle, kSegment, kSquare};
  int overlapping = 0;
  for (T type :
       {T::kPoint, T::kCircle, T::kTwoCircles, T::kLine, T::kPolygon}) {
    const Footprint fp = Footprint::From(Spec(type));
    for (const ConvexShape& obs : obstacles) {
      for (int i = 0; i < 200; ++i) {
        const Pose2 pose(obs.vertices[0].x + 1.5 * u(rng),
                         obs.vertices[0].y + 1.5 * u(rng), 3 * u(rng));
        const DistanceResult r = fp.SignedDistanceWithWitness(pose, obs);
        EXPECT_NEAR(r.distance, fp.SignedDistanceTo(pose.data(), obs), 1e-12);
        EXPECT_NEAR(std::hypot(r.normal.x, r.normal.y), 1.0, 1e-12);
        EXPECT_NEAR((r.on_robot.x - r.on_obstacle.x) * r.normal.x +
                        (r.on_robot.y - r.on_obstacle.y) * r.normal.y,
                    r.distance, 1e-9);
        // On the obstacle's boundary, and on the robot's.
        const double on_obs =
            SignedDistance(Pose2(r.on_obstacle.x, r.on_obstacle.y, 0).data(),
                           ConvexShape{{{0, 0}}, 0}, obs);
        EXPECT_NEAR(on_obs, 0.0, 1e-8);
        EXPECT_NEAR(
            fp.SignedDistanceTo(pose.data(), ConvexShape{{r.on_robot}, 0}), 0.0,
            1e-8);
        // Moving out the nearest part reaches contact; for a union (two
        // circles) the other part may still overlap, so that check is for
        // single-part footprints.
        if (r.distance < 0 && fp.parts.size() == 1) {
          ++overlapping;
          const Pose2 moved(pose.x() - r.distance * r.normal.x,
                            pose.y() - r.distance * r.normal.y, pose.theta());
          EXPECT_NEAR(fp.SignedDistanceTo(moved.data(), obs), 0.0, 1e-8);
        }
      }
    }
  }
  EXPECT_GT(overlapping, 300);
}

TEST(MakeConvexPolygon, OrientsAndRejectsBadPolygons) {
  ConvexShape s;
  ASSERT_TRUE(
      MakeConvexPolygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}}, "/p", &s).ok());
  EXPECT_EQ(s.vertices[1].x, 1.0);  // reversed to counter-clockwise
  EXPECT_EQ(
      MakeConvexPolygon({{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}}, "/p", &s)
          .message(),
      "/p: polygon must be convex (vertex 2 turns right)");
  EXPECT_EQ(
      MakeConvexPolygon({{0, 0}, {2, 2}, {2, 0}, {0, 2}}, "/p", &s).message(),
      "/p: polygon has zero area");  // a bowtie
  std::vector<Vec2>
      star;  // pentagram: every turn is a left turn, but it winds twice
  for (int k = 0; k < 5; ++k)
    star.push_back({std::cos(k * 4 * M_PI / 5), std::sin(k * 4 * M_PI / 5)});
  EXPECT_EQ(MakeConvexPolygon(star, "/p", &s).message(),
            "/p: polygon must not intersect itself");
  EXPECT_EQ(MakeConvexPolygon({{0, 0}, {1, 0}}, "/p", &s).message(),
            "/p: expected at least 3 vertices, got 2");
}

// FCL computes sphere-sphere, sphere-box and sphere-capsule exactly (dependency
// notes): circle robots against circles, axis-aligned boxes and segments with a
// radius.
TEST(SignedDistance, AgreesWithFclWhereFclIsExact) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const Footprint robot = Footprint::From(Spec(T::kCircle));
  auto fcl_distance = [](std::shared_ptr<fcl::CollisionGeometryd> a,
                         const fcl::Transform3d& ta,
                         std::shared_ptr<fcl::CollisionGeometryd> b,
                         const fcl::Transform3d& tb) {
    fcl::CollisionObjectd oa(a, ta), ob(b, tb);
    fcl::DistanceRequestd req;
    fcl::DistanceResultd res;
    fcl::distance(&oa, &ob, req, res);
    return res.min_distance;
  };
  int compared = 0;
  for (int i = 0; i < 1000; ++i) {
    const Pose2 pose(u(rng), u(rng), u(rng));
    fcl::Transform3d tr = fcl::Transform3d::Identity();
    tr.translation() << pose.x(), pose.y(), 0;
    const auto sphere = std::make_shared<fcl::Sphered>(0.5);
    // Circle obstacle at (1, 1) r 0.3.
    const double ours_c =
        robot.SignedDistanceTo(pose.data(), ConvexShape{{{1, 1}}, 0.3});
    fcl::Transform3d tc = fcl::Transform3d::Identity();
    tc.translation() << 1, 1, 0;
    if (ours_c > 0) {
      EXPECT_NEAR(
          ours_c,
          fcl_distance(sphere, tr, std::make_shared<fcl::Sphered>(0.3), tc),
          1e-6);
      ++compared;
    }
    // Box [0.5, 1.5] x [-1, 0] (height 10: tall extrusions are exact).
    const ConvexShape box{{{0.5, -1}, {1.5, -1}, {1.5, 0}, {0.5, 0}}, 0};
    fcl::Transform3d tb = fcl::Transform3d::Identity();
    tb.translation() << 1.0, -0.5, 0;
    const double ours_b = robot.SignedDistanceTo(pose.data(), box);
    if (ours_b > 0) {
      EXPECT_NEAR(ours_b,
                  fcl_distance(sphere, tr,
                               std::make_shared<fcl::Boxd>(1.0, 1.0, 10.0), tb),
                  1e-6);
      ++compared;
    }
    // Capsule: the segment (-1, -2) -> (-1, 0) grown by 0.1, as an FCL capsule
    // along z rotated.
    const ConvexShape cap{{{-1, -2}, {-1, 0}}, 0.1};
    fcl::Transform3d tk = fcl::Transform3d::Identity();
    tk.translation() << -1, -1, 0;
    tk.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())
                      .toRotationMatrix();
    const double ours_k = robot.SignedDistanceTo(pose.data(), cap);
    if (ours_k > 0) {
      EXPECT_NEAR(ours_k,
                  fcl_distance(sphere, tr,
                               std::make_shared<fcl::Capsuled>(0.1, 2.0), tk),
                  1e-6);
      ++compared;
    }
  }
  EXPECT_GT(compared, 2000);
}

// Brute force for polygons: apart, the minimum over boundary samples of one
// shape of the exact point-to-boundary distance of the other; overlapping, the
// minimum over directions of the support overlap.
double BruteForce(const std::vector<Vec2>& a, const std::vector<Vec2>& b,
                  bool overlapping) {
  auto seg = [](Vec2 p, Vec2 s, Vec2 e) {
    const double ex = e.x - s.x, ey = e.y - s.y;
    double t = ((p.x - s.x) * ex + (p.y - s.y) * ey) / (ex * ex + ey * ey);
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(p.x - s.x - t * ex, p.y - s.y - t * ey);
  };
  if (!overlapping) {
    double best = 1e9;
    for (size_t i = 0; i < a.size(); ++i) {
      const Vec2 s = a[i], e = a[(i + 1) % a.size()];
      for (int k = 0; k <= 5000; ++k) {
        const Vec2 p{s.x + (e.x - s.x) * k / 5000.0,
                     s.y + (e.y - s.y) * k / 5000.0};
        for (size_t j = 0; j < b.size(); ++j)
          best = std::min(best, seg(p, b[j], b[(j + 1) % b.size()]));
      }
    }
    return best;
  }
  // The overlap along direction th; minimized over 20,000 directions, then
  // refined by a ternary search around the best (the minimum sits at a kink, so
  // sampling alone converges slowly).
  auto overlap = [&](double th) {
    const double nx = std::cos(th), ny = std::sin(th);
    double amax = -1e9, bmin = 1e9;
    for (const Vec2& v : a) amax = std::max(amax, v.x * nx + v.y * ny);
    for (const Vec2& v : b) bmin = std::min(bmin, v.x * nx + v.y * ny);
    return amax - bmin;
  };
  const int kDirections = 20000;
  const double step = 2 * M_PI / kDirections;
  int best = 0;
  for (int k = 1; k < kDirections; ++k) {
    if (overlap(k * step) < overlap(best * step)) best = k;
  }
  double lo = (best - 1) * step, hi = (best + 1) * step;
  for (int it = 0; it < 200; ++it) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    (overlap(m1) < overlap(m2) ? hi : lo) =
        (overlap(m1) < overlap(m2) ? m2 : m1);
  }
  return -overlap(0.5 * (lo + hi));
}

TEST(SignedDistance, PolygonPairsAgreeWithBruteForce) {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Footprint robot = Footprint::From(Spec(T::kPolygon));
  const ConvexShape tri{{{0, 0}, {0.6, 0.1}, {0.2, 0.5}}, 0};
  int apart = 0, overlapping = 0;
  for (int i = 0; i < 60; ++i) {
    const Pose2 pose(0.3 + 0.6 * u(rng), 0.2 + 0.6 * u(rng), 3 * u(rng));
    std::vector<Vec2> placed;
    for (const Vec2& v : robot.parts[0].vertices) {
      placed.push_back({pose.x() + std::cos(pose.theta()) * v.x -
                            std::sin(pose.theta()) * v.y,
                        pose.y() + std::sin(pose.theta()) * v.x +
                            std::cos(pose.theta()) * v.y});
    }
    const double d = robot.SignedDistanceTo(pose.data(), tri);
    EXPECT_NEAR(d, BruteForce(placed, tri.vertices, d < 0), 1e-6)
        << pose.x() << " " << pose.y();
    (d < 0 ? overlapping : apart)++;
  }
  EXPECT_GT(apart, 5);
  EXPECT_GT(overlapping, 5);
}

// The obstacle residual sees the exact distance, and its autodiff Jacobian
// matches central differences, on 1000 random poses per footprint and obstacle
// type.
TEST(ObstacleConstraint, ValueIsTheSignedDistanceAndJacobianIsExact) {
  const ConvexShape obstacles[] = {kPoint, kCircle, kSegment, kSquare};
  for (T type :
       {T::kPoint, T::kCircle, T::kTwoCircles, T::kLine, T::kPolygon}) {
    const Footprint fp = Footprint::From(Spec(type));
    for (const ConvexShape& obs : obstacles) {
      std::mt19937 rng(23);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      const ObstacleConstraint c{&fp, &obs, 0.4, 0.6};
      std::unique_ptr<ceres::CostFunction> cost(
          MakeValueCost<ObstacleConstraint, 3>(c));
      int bad = 0;
      for (int i = 0; i < 1000; ++i) {
        const Vec2 target = obs.vertices[0];
        std::vector<double> pose = {target.x + 2 * u(rng),
                                    target.y + 2 * u(rng), 3 * u(rng)};
        const auto g = testing::Evaluate(*cost, {pose});
        EXPECT_NEAR(0.4 - g[0], fp.SignedDistanceTo(pose.data(), obs), 1e-12);
        if (!testing::JacobiansMatchNumeric(*cost, {pose})) ++bad;
      }
      // A central difference straddling a switch of nearest feature is not a
      // derivative; such poses are a measure-zero set, a few in a thousand at
      // most.
      EXPECT_LE(bad, 3) << static_cast<int>(type);
    }
  }
}

// A point or circle robot centred on the pose skips the heading's sin and cos
// (core/geometry.h). That is exact: the rotated offset of a vertex at the
// origin adds +-0 to every value and derivative, and the distance at any
// heading equals the distance at heading 0 to the bit, with a zero derivative
// in the heading.
TEST(SignedDistance, CentredRobotSkipsTheHeadingExactly) {
  using J = ceres::Jet<double, 3>;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  auto same = [](const J& a, const J& b) {
    if (std::memcmp(&a.a, &b.a, sizeof(double)) != 0) return false;
    for (int k = 0; k < 3; ++k) {
      if (std::memcmp(&a.v[k], &b.v[k], sizeof(double)) != 0) return false;
    }
    return true;
  };
  for (int trial = 0; trial < 500; ++trial) {
    J pose[3] = {J(u(rng), 0), J(u(rng), 1), J(u(rng), 2)};
    // The skipped arithmetic: x + c 0 - s 0 is x, values and derivatives.
    const J c = cos(pose[2]), sn = sin(pose[2]);
    EXPECT_TRUE(same(pose[0] + c * 0.0 - sn * 0.0, pose[0]));
    EXPECT_TRUE(same(pose[1] + sn * 0.0 + c * 0.0, pose[1]));
    J at_zero[3] = {pose[0], pose[1], J(0.0, 2)};
    for (double radius : {0.0, 0.3}) {
      const ConvexShape robot{{{0.0, 0.0}}, radius};
      for (const ConvexShape* o : {&kPoint, &kCircle, &kSegment, &kSquare}) {
        const J d = SignedDistance(pose, robot, *o);
        EXPECT_TRUE(same(d, SignedDistance(at_zero, robot, *o)));
        EXPECT_EQ(d.v[2], 0.0);
      }
      // And it is the distance: to the point (3, 4), |p - (3, 4)| - radius
      // with the unit vector as its gradient.
      const double dx = pose[0].a - 3, dy = pose[1].a - 4;
      const double r = std::hypot(dx, dy);
      const J d = SignedDistance(pose, robot, kPoint);
      EXPECT_NEAR(d.a, r - radius, 1e-12);
      EXPECT_NEAR(d.v[0], dx / r, 1e-12);
      EXPECT_NEAR(d.v[1], dy / r, 1e-12);
    }
  }
}

}  // namespace
}  // namespace tebvs
