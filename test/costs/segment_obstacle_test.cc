// The clearance between two poses (obstacle_options.segment_clearance): g =
// min_obstacle_dist - d(p(s)), p(s) the pose on the segment nearest the
// obstacle's vertex.
#include "costs/segment_obstacle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "costs/constraint_forms.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

Footprint Circle(double r) {
  FootprintSpec spec;
  spec.type = FootprintSpec::Type::kCircle;
  spec.radius = r;
  return Footprint::From(spec);
}

Footprint Box() {
  FootprintSpec spec;
  spec.type = FootprintSpec::Type::kPolygon;
  spec.vertices = {{-0.2, -0.1}, {0.3, -0.1}, {0.3, 0.1}, {-0.2, 0.1}};
  return Footprint::From(spec);
}

ConvexShape Point(double x, double y, double radius = 0.0) {
  ConvexShape s;
  s.vertices = {{x, y}};
  s.radius = radius;
  return s;
}

TEST(SegmentObstacleConstraint, ValuesAgainstHandComputed) {
  const Footprint robot = Circle(0.1);
  const ConvexShape point = Point(0.3, 0.15);
  const SegmentObstacleConstraint c{&robot, &point, 0.2};
  // a -> b along the x axis: the nearest place is x = 0.3, 0.15 from the
  // point, 0.05 from the robot's edge: g = 0.2 - 0.05.
  const double a[3] = {0, 0, 0}, b[3] = {0.4, 0, 0.4};
  EXPECT_NEAR(c.Fraction(a, b), 0.75, 1e-15);
  double g;
  ASSERT_TRUE(c(a, b, &g));
  EXPECT_NEAR(g, 0.15, 1e-12);
  // Either pose alone is farther: |(0.3, 0.15)| - 0.1 and |(0.1, 0.15)| - 0.1.
  EXPECT_GT(std::hypot(0.1, 0.15) - 0.1, 0.05 + 1e-3);
  // Beyond the end the nearest place is the end pose.
  const double c2[3] = {0, 0, 0}, d2[3] = {0.2, 0, 0};
  EXPECT_EQ(c.Fraction(c2, d2), 1.0);
  ASSERT_TRUE(c(c2, d2, &g));
  EXPECT_NEAR(g, 0.2 - (std::hypot(0.1, 0.15) - 0.1), 1e-12);
  // A circle obstacle: its radius counts.
  const ConvexShape circle = Point(0.3, 0.3, 0.05);
  const SegmentObstacleConstraint cc{&robot, &circle, 0.2};
  ASSERT_TRUE(cc(a, b, &g));
  EXPECT_NEAR(g, 0.2 - (0.3 - 0.1 - 0.05), 1e-12);
}

TEST(SegmentObstacleConstraint, HeadingIsInterpolatedForAPolygon) {
  const Footprint box = Box();
  const ConvexShape point = Point(0.5, 0.3);
  const SegmentObstacleConstraint c{&box, &point, 0.2};
  // Halfway along a turn from 0 to pi/2 the box is at 45 degrees.
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, M_PI / 2};
  double g;
  ASSERT_TRUE(c(a, b, &g));
  const double p[3] = {0.5, 0, M_PI / 4};
  EXPECT_NEAR(g, 0.2 - box.SignedDistanceTo(p, point), 1e-12);
  // The turn is wrapped: from 3.0 to -3.0 goes through pi.
  const double e[3] = {0, 0, 3.0}, f[3] = {1, 0, -3.0};
  ASSERT_TRUE(c(e, f, &g));
  const double q[3] = {0.5, 0, 3.0 + (2 * M_PI - 6.0) / 2};
  EXPECT_NEAR(g, 0.2 - box.SignedDistanceTo(q, point), 1e-12);
}

TEST(SegmentObstaclePenalty, ValueIsTheWeightedExcess) {
  const Footprint robot = Circle(0.1);
  const ConvexShape point = Point(0.3, 0.15);
  const SegmentObstacleConstraint c{&robot, &point, 0.2};
  // sqrt(2 w) (g + eps) with w 50, g 0.15, eps 0.01.
  std::unique_ptr<ceres::CostFunction> cost(
      CreateSegmentObstaclePenalty(c, MakeSpec<1>({50}, {0.01})));
  EXPECT_NEAR(Evaluate(*cost, {{0, 0, 0}, {0.4, 0, 0.4}})[0], 10.0 * 0.16,
              1e-12);
  // weight_adapt_factor's scale multiplies the weight.
  double scale = 4.0;
  std::unique_ptr<ceres::CostFunction> scaled(
      CreateSegmentObstaclePenalty(c, MakeSpec<1>({50}, {0.01}, &scale)));
  EXPECT_NEAR(Evaluate(*scaled, {{0, 0, 0}, {0.4, 0, 0.4}})[0],
              2.0 * 10.0 * 0.16, 1e-12);
}

TEST(SegmentObstaclePenalty, ZeroWhenSatisfied) {
  const Footprint robot = Circle(0.1);
  const ConvexShape point = Point(0.3, 0.5);  // 0.4 from the robot's edge
  const SegmentObstacleConstraint c{&robot, &point, 0.2};
  std::unique_ptr<ceres::CostFunction> cost(
      CreateSegmentObstaclePenalty(c, MakeSpec<1>({50}, {0.01})));
  EXPECT_EQ(Evaluate(*cost, {{0, 0, 0}, {0.4, 0, 0.4}})[0], 0.0);
  EXPECT_EQ(Evaluate(*cost, {{0, 0, 0}, {0, 0, 0}})[0], 0.0);  // no length
}

// Segments of 0.1-0.7 m: the derivatives go through s (for a point or circle
// robot d's derivative in s is zero at an interior s; for a box the heading
// moves with s).
TEST(SegmentObstacleConstraint, JacobianMatchesNumericDifferentiation) {
  const Footprint circle_robot = Circle(0.15);
  const Footprint point_robot = Footprint::From(FootprintSpec{});
  const Footprint box = Box();
  const ConvexShape point = Point(0.4, 0.3);
  const ConvexShape circle = Point(-0.5, 0.6, 0.1);
  for (const Footprint* f : {&circle_robot, &point_robot, &box}) {
    for (const ConvexShape* o : {&point, &circle}) {
      const SegmentObstacleConstraint c{f, o, 0.2};
      std::unique_ptr<ceres::CostFunction> value(
          MakeValueCost<SegmentObstacleConstraint, 3, 3>(c));
      std::unique_ptr<ceres::CostFunction> penalty(
          CreateSegmentObstaclePenalty(c, MakeSpec<1>({50}, {0.0})));
      testing::ExpectJacobiansMatchNumericOnRandomSegments(
          {value.get(), penalty.get()}, 11, /*with_dt=*/false);
    }
  }
}

// A polygon robot on a short turning segment (below kDifferentiatedLength): s
// is a constant of the derivatives, so the Jacobian does not grow as 1 /
// length^2 (differentiated through s it was 368 at 1 cm and 3.8e6 at 0.1 mm).
TEST(SegmentObstacleConstraint, PolygonJacobianStaysBoundedOnShortSegments) {
  const Footprint box = Box();
  const ConvexShape point = Point(0.005e-2, 0.45);
  const SegmentObstacleConstraint c{&box, &point, 0.2};
  std::unique_ptr<ceres::CostFunction> value(
      MakeValueCost<SegmentObstacleConstraint, 3, 3>(c));
  for (double len : {1e-2, 1e-4, 1e-6}) {
    std::vector<double> a = {0, 0, 0.4}, b = {len, 0, -0.4};
    const double* params[2] = {a.data(), b.data()};
    double g, ja[3], jb[3];
    double* jac[2] = {ja, jb};
    ASSERT_TRUE(value->Evaluate(params, &g, jac));
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(std::abs(ja[k]), 2.0) << "length " << len;
      EXPECT_LT(std::abs(jb[k]), 2.0) << "length " << len;
    }
  }
}

}  // namespace
}  // namespace tebvs
