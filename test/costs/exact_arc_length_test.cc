// exact_arc_length (teb_local_planner's trajectory.exact_arc_length): the
// velocity and acceleration terms of a diff-drive or car-like robot take the
// arc length |turn * chord / (2 sin(turn / 2))| instead of the chord.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "core/se2.h"
#include "costs/acceleration.h"
#include "costs/constraint_forms.h"
#include "costs/velocity.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

double Arc(double chord, double turn) {
  return std::abs(turn * chord / (2 * std::sin(turn / 2)));
}

TEST(ArcLengthFactor, IsTheArcOverTheChord) {
  for (double turn : {-3.1, -1.0, -0.01, -1e-4, 1e-5, 0.002, 0.5, 2.0, 3.1}) {
    EXPECT_NEAR(ArcLengthFactor(turn), Arc(1.0, turn), 1e-12) << turn;
  }
  EXPECT_EQ(ArcLengthFactor(0.0), 1.0);
}

TEST(ExactArcLength, VelocityValueIsArcOverDt) {
  // Chord 0.3 m turning by 1 rad in 0.5 s; heading along the chord's start.
  const double chord = 0.3, turn = 1.0;
  double a[3] = {0, 0, -0.5}, b[3] = {chord, 0, 0.5}, dt = 0.5, g[4];
  VelocityConstraint c{0.4, 0.2, 3.0};
  ASSERT_TRUE(c(a, b, &dt, g));
  EXPECT_NEAR(g[0], chord / dt - 0.4, 1e-12);  // the chord by default
  c.exact_arc_length = true;
  ASSERT_TRUE(c(a, b, &dt, g));
  EXPECT_NEAR(g[0], Arc(chord, turn) / dt - 0.4, 1e-12);
  EXPECT_NEAR(g[2], turn / dt - 3.0, 1e-12);  // omega is unchanged
}

TEST(ExactArcLength, AccelerationUsesArcSpeeds) {
  // Two segments: a straight one (v1 = 0.2) and one turning by 1 rad (chord
  // 0.2, v2 = arc / 1 s).
  double a[3] = {0, 0, 0}, b[3] = {0.2, 0, -0.5}, c3[3] = {0.4, 0, 0.5};
  double dt1 = 1.0, dt2 = 1.0, g[4];
  // b -> c: chord 0.2, heading -0.5 at b: the chord's direction is 0, so b
  // drives forward.
  AccelerationConstraint acc{0.5, 0.5};
  acc.exact_arc_length = true;
  ASSERT_TRUE(acc(a, b, c3, &dt1, &dt2, g));
  const double v1 = Arc(0.2, -0.5), v2 = Arc(0.2, 1.0);
  EXPECT_NEAR(g[0], (v2 - v1) - 0.5, 1e-12);
  AccelerationStartConstraint start{0.5, 0.5, 0.0, 0.0, true};
  ASSERT_TRUE(start(b, c3, &dt2, g));
  EXPECT_NEAR(g[0], v2 - 0.5, 1e-12);
  AccelerationGoalConstraint goal{0.5, 0.5, 0.0, true};
  ASSERT_TRUE(goal(b, c3, &dt2, g));
  EXPECT_NEAR(g[0], -v2 - 0.5, 1e-12);
}

TEST(ExactArcLength, StraightSegmentsAreUnchangedAndZeroWhenSatisfied) {
  const PenaltySpec<4> spec =
      MakeSpec<4>({2, 2, 1, 1}, {0.05, 0.05, 0.05, 0.05});
  VelocityConstraint chord{0.4, 0.2, 0.3}, arc{0.4, 0.2, 0.3, true};
  std::unique_ptr<ceres::CostFunction> a(CreateVelocityPenalty(chord, spec));
  std::unique_ptr<ceres::CostFunction> b(CreateVelocityPenalty(arc, spec));
  // Straight: the same bits.
  EXPECT_EQ(Evaluate(*a, {{0, 0, 0}, {0.6, 0, 0}, {1.0}}),
            Evaluate(*b, {{0, 0, 0}, {0.6, 0, 0}, {1.0}}));
  // A slow turning segment is within the limits either way.
  for (double x : Evaluate(*b, {{0, 0, -0.1}, {0.2, 0, 0.1}, {1.0}}))
    EXPECT_EQ(x, 0.0);
  // A chord within the limit whose arc is not: only the arc form penalizes.
  // Chord 0.34 at 1 s turning 2 rad (arc 0.34 / sin(1) = 0.404; limit 0.35
  // with epsilon): omega 2 is over its limit too, so look at v only.
  EXPECT_EQ(Evaluate(*a, {{0, 0, -1}, {0.34, 0, 1}, {1.0}})[0], 0.0);
  EXPECT_GT(Evaluate(*b, {{0, 0, -1}, {0.34, 0, 1}, {1.0}})[0], 0.0);
}

TEST(ExactArcLength, JacobiansMatchNumericDifferentiation) {
  std::mt19937 rng(13);
  VelocityConstraint v{0.4, 0.2, 0.3, true};
  AccelerationConstraint acc{0.5, 0.5, true};
  AccelerationStartConstraint start{0.5, 0.5, 0.1, 0.1, true};
  AccelerationGoalConstraint goal{0.5, 0.5, 0.0, true};
  std::unique_ptr<ceres::CostFunction> cv(
      MakeValueCost<VelocityConstraint, 3, 3, 1>(v));
  std::unique_ptr<ceres::CostFunction> ca(
      MakeValueCost<AccelerationConstraint, 3, 3, 3, 1, 1>(acc));
  std::unique_ptr<ceres::CostFunction> cs(
      MakeValueCost<AccelerationStartConstraint, 3, 3, 1>(start));
  std::unique_ptr<ceres::CostFunction> cg(
      MakeValueCost<AccelerationGoalConstraint, 3, 3, 1>(goal));
  for (int i = 0; i < 200; ++i) {
    const auto s = testing::RandomSegment(&rng, i % 2 == 1);
    const auto t = testing::RandomSegment(&rng, i % 2 == 1);
    EXPECT_TRUE(JacobiansMatchNumeric(*cv, {s.a, s.b, s.dt}));
    EXPECT_TRUE(JacobiansMatchNumeric(*cs, {s.a, s.b, s.dt}));
    EXPECT_TRUE(JacobiansMatchNumeric(*cg, {s.a, s.b, s.dt}));
    // Three poses: b continues from s.b by t's relative motion.
    std::vector<double> c = {s.b[0] + (t.b[0] - t.a[0]),
                             s.b[1] + (t.b[1] - t.a[1]),
                             s.b[2] + (t.b[2] - t.a[2])};
    // Keep the second segment's forward sign clear of its kink.
    const double fwd =
        std::cos(s.b[2]) * (c[0] - s.b[0]) + std::sin(s.b[2]) * (c[1] - s.b[1]);
    if (std::abs(fwd) < 1e-3) continue;
    EXPECT_TRUE(JacobiansMatchNumeric(*ca, {s.a, s.b, c, s.dt, t.dt}));
  }
  // Near a straight segment (the series branch) too.
  const std::vector<double> a = {0, 0, 0}, b = {0.3, 0, 1e-4}, dt = {0.5};
  EXPECT_TRUE(JacobiansMatchNumeric(*cv, {a, b, dt}));
}

}  // namespace
}  // namespace tebvs
