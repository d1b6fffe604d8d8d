// TEB-VS: the closed-form updates, and problems where classic TEB visibly
// violates its limits while TEB-VS holds every split family to 1e-4.
#include "admm/admm.h"

#include <gtest/gtest.h>

#include <random>

#include "core/json_io.h"

namespace tebvs {
namespace {

TEST(UpdateInequality, HandComputedValues) {
  // Violated (g = 0.3): no slack, the price rises by rho * g.
  InequalityUpdate u = UpdateInequality(0.3, 0.1, 1.0, 10.0);
  EXPECT_DOUBLE_EQ(u.slack, 0.0);
  EXPECT_DOUBLE_EQ(u.multiplier, 1.0 + 10.0 * 0.3);
  EXPECT_DOUBLE_EQ(u.primal, 0.3);
  EXPECT_DOUBLE_EQ(u.dual, 10.0 * 0.1);
  // Slack of a satisfied constraint: v = -g - eta / rho, and the price drops to
  // 0.
  u = UpdateInequality(-0.5, 0.0, 2.0, 10.0);
  EXPECT_DOUBLE_EQ(u.slack, 0.5 - 0.2);
  EXPECT_DOUBLE_EQ(u.multiplier, 0.0);
  EXPECT_DOUBLE_EQ(u.primal, 0.2);
  // Satisfied with a price too high to keep: slack 0, price reduced.
  u = UpdateInequality(-0.05, 0.0, 2.0, 10.0);
  EXPECT_DOUBLE_EQ(u.slack, 0.0);
  EXPECT_DOUBLE_EQ(u.multiplier, 1.5);
}

TEST(UpdateInequality, MultipliersStayNonNegative) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 10000; ++i) {
    const InequalityUpdate r = UpdateInequality(
        u(rng), std::abs(u(rng)), std::abs(u(rng)), 0.1 + std::abs(u(rng)));
    EXPECT_GE(r.multiplier, 0.0);
    EXPECT_GE(r.slack, 0.0);
  }
}

Problem Load(const std::string& rel) {
  StatusOr<Problem> p =
      LoadProblemFile(std::string(TEBVS_SOURCE_DIR) + "/" + rel);
  EXPECT_TRUE(p.ok()) << p.status().message();
  return *p;
}

// Classic TEB bends the limits; TEB-VS with its defaults (limit families split,
// rho growth) holds every split family to 1e-4 while start and goal stay exact.
class TebVsExampleTest : public ::testing::TestWithParam<const char*> {};

TEST_P(TebVsExampleTest, HoldsTheLimitsClassicTebBends) {
  Problem p = Load(std::string("examples/") + GetParam());
  p.method = Method::kTeb;
  StatusOr<Result> teb = MakePlanner().Plan(p);
  p.method = Method::kTebVs;
  StatusOr<Result> vs = MakePlanner().Plan(p);
  ASSERT_TRUE(teb.ok() && vs.ok()) << vs.status().message();
  EXPECT_GT(std::max(teb->violations.velocity, teb->violations.acceleration),
            0.02);
  EXPECT_EQ(vs->method, Method::kTebVs);
  EXPECT_LE(vs->violations.velocity, 1e-4);
  EXPECT_LE(vs->violations.angular_velocity, 1e-4);
  EXPECT_LE(vs->violations.acceleration, 1e-4);
  EXPECT_LE(vs->violations.angular_acceleration, 1e-4);
  EXPECT_EQ(vs->trajectory.front().x, p.start.pose.x());
  EXPECT_EQ(vs->trajectory.front().theta, p.start.pose.theta());
  EXPECT_EQ(vs->trajectory.back().x, p.goal.pose.x());
  EXPECT_EQ(vs->trajectory.back().theta, p.goal.pose.theta());
  ASSERT_FALSE(vs->admm_history.empty());
  EXPECT_EQ(vs->stats.admm_iterations,
            static_cast<int>(vs->admm_history.size()));
  for (const AdmmIteration& h : vs->admm_history) {
    EXPECT_GE(h.primal_residual, 0.0);
    EXPECT_GE(h.dual_residual, 0.0);
  }
  // rho only grows (rho_growth), from admm.rho.
  EXPECT_EQ(vs->admm_history.front().rho, p.config.admm.rho);
  for (size_t i = 1; i < vs->admm_history.size(); ++i) {
    EXPECT_GE(vs->admm_history[i].rho, vs->admm_history[i - 1].rho);
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, TebVsExampleTest,
                         ::testing::Values("paper_case.json", "straight.json",
                                           "lateral_offset.json",
                                           "goal_behind.json", "omni.json"),
                         [](const auto& info) {
                           std::string n = info.param;
                           return n.substr(0, n.find('.'));
                         });

TEST(TebVs, PaperPresetSplitsOnlyTheVelocityLimits) {
  Problem p = Load("examples/paper_case.json");
  p.method = Method::kTebVs;
  p.config.admm.preset = "paper";
  StatusOr<Result> vs = MakePlanner().Plan(p);
  ASSERT_TRUE(vs.ok());
  EXPECT_LE(vs->violations.velocity, 1e-4);
  EXPECT_LE(vs->violations.angular_velocity, 1e-4);
}

TEST(TebVs, SameInputSameAnswer) {
  Problem p = Load("examples/straight.json");
  p.method = Method::kTebVs;
  StatusOr<Result> a = MakePlanner().Plan(p);
  StatusOr<Result> b = MakePlanner().Plan(p);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->trajectory.size(), b->trajectory.size());
  for (size_t i = 0; i < a->trajectory.size(); ++i) {
    EXPECT_EQ(a->trajectory[i].x, b->trajectory[i].x);
    EXPECT_EQ(a->trajectory[i].t, b->trajectory[i].t);
  }
}

TEST(TebVs, PlainPlannerRejectsItClearly) {
  Problem p = Load("examples/straight.json");
  p.method = Method::kTebVs;
  EXPECT_EQ(
      Planner().Plan(p).status().message(),
      "/method: \"teb_vs\" needs a planner from tebvs::MakePlanner() (admm/)");
}

}  // namespace
}  // namespace tebvs
