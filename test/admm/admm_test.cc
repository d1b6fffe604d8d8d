// TEB-VS: the closed-form updates, and problems where classic TEB visibly
// violates its limits while TEB-VS holds every split family to 1e-4.
#include "admm/admm.h"

#include <gtest/gtest.h>

#include <random>

#include "core/json_io.h"
#include "teb/teb_problem.h"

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

// A receding-horizon step: the multipliers of the previous plan seed the next
// one, which starts much closer to feasibility than a cold plan of the same
// problem.
TEST(TebVs, WarmStartCarriesTheMultipliers) {
  Problem p = Load("examples/straight.json");
  p.method = Method::kTebVs;
  Planner planner = MakePlanner();
  StatusOr<Result> first = planner.Plan(p);
  ASSERT_TRUE(first.ok());
  const TrajectoryPoint& q = first->trajectory[2];
  p.start.pose = Pose2(q.x, q.y, q.theta);
  p.start.v = q.v;
  p.start.omega = q.omega;
  StatusOr<Result> warm = planner.Plan(p);
  StatusOr<Result> cold = MakePlanner().Plan(p);
  ASSERT_TRUE(warm.ok() && cold.ok());
  EXPECT_LT(warm->admm_history.front().primal_residual,
            0.1 * cold->admm_history.front().primal_residual);
  EXPECT_LE(warm->violations.velocity, 1e-4);
  EXPECT_LE(warm->violations.acceleration, 1e-4);
}

// Three ADMM iterations on one problem re-solved after each multiplier update,
// against the same iterations with the problem rebuilt from scratch every time:
// the same bands to 1e-9.
TEST(TebVs, ResolvingEqualsRebuilding) {
  Problem p = Load("examples/paper_case.json");
  const auto families = SplitFamilies(p.config.admm);
  Band init;
  init.InitStraight(p.start.pose, p.goal.pose, BandInitOptions::From(p.config));
  init.AutoResize(0.3, 0.1, 3, 500);
  BandedLmOptions lm;
  auto iterate = [&](TebProblem* t, std::vector<double>* slack,
                     std::vector<double>* eta) {
    t->rho() = 10.0;
    const auto& comps = t->split_components();
    for (size_t k = 0; k < comps.size(); ++k) {
      *comps[k].slack = (*slack)[k];
      *comps[k].multiplier = (*eta)[k];
    }
    t->MakeBandedSolver().Solve(lm);
    std::vector<double> g;
    double f;
    t->EvaluateSplit(&g, &f);
    for (size_t k = 0; k < comps.size(); ++k) {
      const InequalityUpdate u =
          UpdateInequality(g[k], (*slack)[k], (*eta)[k], 10.0);
      (*slack)[k] = u.slack;
      (*eta)[k] = u.multiplier;
    }
  };
  Band a = init, b = init;
  TebProblem kept(&a, p, {}, DtLowerBound::kManifold, nullptr, &families);
  const size_t n = kept.split_components().size();
  ASSERT_GT(n, 100u);
  std::vector<double> sa(n, 0.0), ea(n, 0.0), sb(n, 0.0), eb(n, 0.0);
  for (int it = 0; it < 3; ++it) {
    iterate(&kept, &sa, &ea);
    TebProblem fresh(&b, p, {}, DtLowerBound::kManifold, nullptr, &families);
    iterate(&fresh, &sb, &eb);
  }
  for (int i = 0; i < a.num_poses(); ++i) {
    EXPECT_NEAR(a.pose(i).x(), b.pose(i).x(), 1e-9);
    EXPECT_NEAR(a.pose(i).theta(), b.pose(i).theta(), 1e-9);
  }
  for (size_t k = 0; k < n; ++k) EXPECT_NEAR(ea[k], eb[k], 1e-9);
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
