#include "costs/turning_radius.h"

#include <gtest/gtest.h>

#include "costs/constraint_forms.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

TEST(TurningRadiusPenalty, ValueOfATightTurn) {
  // 0.5 m while turning 0.5 rad: R = 1 m against 2 m.
  std::unique_ptr<ceres::CostFunction> cost(
      CreateTurningRadiusPenalty({2.0}, MakeSpec<1>({1}, {0})));
  EXPECT_NEAR(Evaluate(*cost, {{0, 0, 0}, {0.5, 0, 0.5}})[0],
              std::sqrt(2.0) * 1.0, 1e-12);
  // Rotation in place: R = 0, g = 2.
  EXPECT_NEAR(Evaluate(*cost, {{0, 0, 0}, {0, 0, 0.5}})[0],
              std::sqrt(2.0) * 2.0, 1e-6);
}

TEST(TurningRadiusPenalty, ZeroForWideTurnsAndStraightLines) {
  std::unique_ptr<ceres::CostFunction> cost(
      CreateTurningRadiusPenalty({2.0}, MakeSpec<1>({1}, {0})));
  EXPECT_EQ(Evaluate(*cost, {{0, 0, 0}, {0.5, 0, 0.2}})[0], 0.0);  // R = 2.5
  EXPECT_EQ(Evaluate(*cost, {{0, 0, 0}, {0.5, 0, 0.0}})[0], 0.0);  // straight
}

// The radius form (classic TEB, violations): g = min_turning_radius - R, a
// straight segment's R = 1e9 m.
TEST(TurningRadiusConstraint, RadiusFormIsThePlainBound) {
  std::unique_ptr<ceres::CostFunction> value(
      MakeValueCost<TurningRadiusConstraint, 3, 3>({2.0}));
  EXPECT_NEAR(Evaluate(*value, {{0, 0, 0}, {0.5, 0, 0.2}})[0], 2.0 - 2.5,
              1e-12);  // R = 2.5 m
  EXPECT_NEAR(Evaluate(*value, {{0, 0, 0}, {0.5, 0, 0.1}})[0], 2.0 - 5.0,
              1e-12);  // R = 5 m
  EXPECT_NEAR(Evaluate(*value, {{0, 0, 0}, {0.5, 0, 0.5}})[0], 2.0 - 1.0,
              1e-12);  // R = 1 m: violated by 1 m
  EXPECT_LT(Evaluate(*value, {{0, 0, 0}, {0.5, 0, 0.0}})[0], -1e8);  // straight
}

TEST(TurningRadiusConstraint, JacobianMatchesNumericDifferentiation) {
  std::mt19937 rng(7);
  std::unique_ptr<ceres::CostFunction> value(
      MakeValueCost<TurningRadiusConstraint, 3, 3>({2.0}));
  for (int i = 0; i < 200; ++i) {
    auto s = testing::RandomSegment(&rng);
    if (std::abs(s.b[2] - s.a[2]) < 0.05)
      s.b[2] += 0.1;  // away from the straight-line cap
    EXPECT_TRUE(JacobiansMatchNumeric(*value, {s.a, s.b}));
  }
}

// TEB-VS's split form: g = (|dtheta| min_turning_radius - |d|) / split_length
// (the angle form, costs/turning_radius.h), evaluated bare.
struct SplitValue {
  static constexpr int kNumConstraints = 1;
  TurningRadiusConstraint c;
  template <typename T>
  bool operator()(const T* a, const T* b, T* g) const {
    return c.SplitForm(a, b, g);
  }
};

std::unique_ptr<ceres::CostFunction> SplitValueCost(double split_length) {
  return std::unique_ptr<ceres::CostFunction>(MakeValueCost<SplitValue, 3, 3>(
      {TurningRadiusConstraint{2.0, split_length}}));
}

TEST(TurningRadiusConstraint, SplitFormValue) {
  auto value = SplitValueCost(0.15);
  // 0.5 m while turning 0.5 rad (R = 1 m against 2 m): (0.5 * 2 - 0.5) / 0.15.
  EXPECT_NEAR(Evaluate(*value, {{0, 0, 0}, {0.5, 0, 0.5}})[0], 0.5 / 0.15,
              1e-12);
  // Rotation in place: no 1 / |d|, g = 0.5 * 2 / 0.15 (SafeNorm's 5e-10).
  EXPECT_NEAR(Evaluate(*value, {{0, 0, 0}, {0, 0, 0.5}})[0], 1.0 / 0.15, 1e-8);
  // The turn is wrapped: 3 -> -3 rad turns 2 pi - 6 = 0.2832 rad.
  EXPECT_NEAR(Evaluate(*value, {{0, 0, 3.0}, {0.4, 0, -3.0}})[0],
              ((2 * M_PI - 6.0) * 2.0 - 0.4) / 0.15, 1e-12);
  // Scaled by 1 / split_length only.
  EXPECT_NEAR(Evaluate(*SplitValueCost(1.0), {{0, 0, 0}, {0.5, 0, 0.5}})[0],
              0.5, 1e-12);
}

// Zero on the bound (R = min_turning_radius), negative beyond it and for a
// straight segment (no cap needed: g >= -|d| / split_length), and of the
// radius form's sign everywhere: the two forms bound the same set.
TEST(TurningRadiusConstraint, SplitFormZeroOnTheBoundNegativeWhenSatisfied) {
  auto value = SplitValueCost(0.15);
  std::unique_ptr<ceres::CostFunction> radius(
      MakeValueCost<TurningRadiusConstraint, 3, 3>({2.0, 0.15}));
  EXPECT_NEAR(Evaluate(*value, {{0, 0, 0}, {0.5, 0, 0.25}})[0], 0.0,
              1e-15);  // R = 2 m
  EXPECT_NEAR(Evaluate(*value, {{0, 0, 0}, {0.5, 0, 0.2}})[0],
              (0.4 - 0.5) / 0.15, 1e-12);  // R = 2.5 m
  EXPECT_NEAR(Evaluate(*value, {{0, 0, 0}, {0.5, 0, 0.0}})[0], -0.5 / 0.15,
              1e-12);  // straight
  std::mt19937 rng(11);
  int active = 0;
  for (int i = 0; i < 400; ++i) {
    const auto s = testing::RandomSegment(&rng, i % 2 == 1);
    const double g_split = Evaluate(*value, {s.a, s.b})[0];
    const double g_radius = Evaluate(*radius, {s.a, s.b})[0];
    if (std::abs(g_radius) < 1e-9) continue;
    EXPECT_EQ(g_split > 0.0, g_radius > 0.0) << i;
    active += g_radius > 0.0;
  }
  EXPECT_GT(active, 50);  // both sides sampled
  EXPECT_LT(active, 350);
}

TEST(TurningRadiusConstraint, SplitFormJacobianMatchesNumericDifferentiation) {
  auto value = SplitValueCost(0.15);
  std::mt19937 rng(13);
  for (int i = 0; i < 200; ++i) {
    auto s = testing::RandomSegment(&rng, i % 2 == 1);
    if (std::abs(s.b[2] - s.a[2]) < 0.01) s.b[2] += 0.05;  // |dtheta|'s kink
    EXPECT_TRUE(JacobiansMatchNumeric(*value, {s.a, s.b})) << i;
  }
  // Derivatives bounded and exact: d g / d theta_b = min_turning_radius /
  // split_length, d g / d x_b = -1 / split_length (straight ahead).
  double a[3] = {0, 0, 0}, b[3] = {0.1, 0, 0.01};
  const double* params[2] = {a, b};
  double r[1], ja[3], jb[3];
  double* jac[2] = {ja, jb};
  ASSERT_TRUE(value->Evaluate(params, r, jac));
  EXPECT_NEAR(jb[2], 2.0 / 0.15, 1e-12);
  EXPECT_NEAR(jb[0], -1.0 / 0.15, 1e-12);
  EXPECT_NEAR(ja[2], -2.0 / 0.15, 1e-12);
}

// In the cost: a split component takes the angle form, r = sqrt(rho) (g + v +
// eta / rho), zero at the slack update's fixed point v = -g; the penalty
// (classic TEB, and TEB-VS's classic phase while *active is false) stays the
// radius form's sqrt(2 w) max(0, min_turning_radius - R).
TEST(TurningRadiusPenalty, SplitComponentTakesTheAngleForm) {
  const TurningRadiusConstraint c{2.0, 0.15};
  double slack[1] = {0.0}, eta[1] = {0.0}, rho = 10.0;
  bool active = true;
  PenaltySpec<1> spec = MakeSpec<1>({1}, {0});
  spec.split = {true};
  spec.slack = slack;
  spec.multiplier = eta;
  spec.rho = &rho;
  spec.active = &active;
  std::unique_ptr<ceres::CostFunction> cost(
      CreateTurningRadiusPenalty(c, spec));
  const testing::Params tight = {{0, 0, 0}, {0.5, 0, 0.5}};  // R = 1 m
  const double g = 0.5 / 0.15;
  eta[0] = 2.0;
  EXPECT_NEAR(Evaluate(*cost, tight)[0], std::sqrt(10.0) * (g + 0.2), 1e-12);
  // A satisfied component (R = 2.5 m) at its slack v = -g, eta = 0: zero.
  eta[0] = 0.0;
  slack[0] = 0.1 / 0.15;
  EXPECT_NEAR(Evaluate(*cost, {{0, 0, 0}, {0.5, 0, 0.2}})[0], 0.0, 1e-12);
  EXPECT_TRUE(JacobiansMatchNumeric(*cost, tight));
  // The classic phase: the radius form's penalty, whatever the split state.
  active = false;
  EXPECT_NEAR(Evaluate(*cost, tight)[0], std::sqrt(2.0) * 1.0, 1e-12);
  EXPECT_EQ(Evaluate(*cost, {{0, 0, 0}, {0.5, 0, 0.2}})[0], 0.0);
}

}  // namespace
}  // namespace tebvs
