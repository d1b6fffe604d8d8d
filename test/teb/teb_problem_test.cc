#include "teb/teb_problem.h"

#include <gtest/gtest.h>

#include <random>

#include "core/se2.h"
#include "costs/penalty_spec.h"

namespace tebvs {
namespace {

// A wiggly band: a straight line with noise on every free value.
Band NoisyBand(int poses, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Band b;
  for (int i = 0; i < poses; ++i) {
    b.poses().emplace_back(0.15 * i + 0.05 * u(rng), 0.05 * u(rng),
                           0.3 * u(rng));
    if (i > 0) b.dts().push_back(0.3 + 0.1 * u(rng));
  }
  return b;
}

double Sign(double x) { return x < 0 ? -1.0 : 1.0; }

// teb_local_planner's chi^2 of a band, written from its edge definitions (exact
// direction sign instead of its fast_sigmoid): sum over edges of e^T diag(w) e.
double TebChiSquare(const Band& b, const Problem& p) {
  const RobotOptions& r = p.config.robot;
  const OptimizationOptions& o = p.config.optimization;
  const double eps = o.penalty_epsilon;
  const int n = b.num_intervals();
  std::vector<double> v(n), w(n);
  double chi2 = 0;
  for (int i = 0; i < n; ++i) {
    const Pose2& a = b.pose(i);
    const Pose2& c = b.pose(i + 1);
    const double dx = c.x() - a.x(), dy = c.y() - a.y();
    v[i] = Sign(std::cos(a.theta()) * dx + std::sin(a.theta()) * dy) *
           std::hypot(dx, dy) / b.dt(i);
    w[i] = NormalizeAngle(c.theta() - a.theta()) / b.dt(i);
    const double ev =
        PenaltyBoundToInterval(v[i], -r.max_vel_x_backwards, r.max_vel_x, eps);
    const double ew = PenaltyBoundToInterval(w[i], r.max_vel_theta, eps);
    chi2 += o.weight_max_vel_x * ev * ev + o.weight_max_vel_theta * ew * ew;
    const double nh =
        std::abs((std::cos(a.theta()) + std::cos(c.theta())) * dy -
                 (std::sin(a.theta()) + std::sin(c.theta())) * dx);
    const double fd = PenaltyBoundFromBelow(
        std::cos(a.theta()) * dx + std::sin(a.theta()) * dy, 0, 0);
    chi2 += o.weight_kinematics_nh * nh * nh +
            o.weight_kinematics_forward_drive * fd * fd;
    chi2 += o.weight_optimaltime * b.dt(i) * b.dt(i);
  }
  auto acc = [&](double v1, double v2, double w1, double w2, double dt_sum) {
    const double ea =
        PenaltyBoundToInterval(2 * (v2 - v1) / dt_sum, r.acc_lim_x, eps);
    const double et =
        PenaltyBoundToInterval(2 * (w2 - w1) / dt_sum, r.acc_lim_theta, eps);
    return o.weight_acc_lim_x * ea * ea + o.weight_acc_lim_theta * et * et;
  };
  chi2 += acc(p.start.v, v[0], p.start.omega, w[0], 2 * b.dt(0));
  for (int i = 0; i + 1 < n; ++i)
    chi2 += acc(v[i], v[i + 1], w[i], w[i + 1], b.dt(i) + b.dt(i + 1));
  chi2 += acc(v[n - 1], p.goal.v, w[n - 1], 0.0, 2 * b.dt(n - 1));
  return chi2;
}

TEST(TebProblem, CeresCostEqualsTebLocalPlannerChiSquare) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    Band band = NoisyBand(30, seed);
    Problem p;
    p.start.v = 0.1;
    p.config.robot.max_vel_x = 0.3;  // make the velocity penalties bite
    const double expected = TebChiSquare(band, p);
    TebProblem teb(&band, p, {}, DtLowerBound::kManifold);
    EXPECT_NEAR(teb.TotalCost(), expected, 1e-9 * expected) << seed;
    EXPECT_GT(expected, 1.0);
  }
}

// The final cost per term is evaluated on the blocks directly, without a
// ceres::Problem (TebProblem builds one only when asked): the same figure to
// the bit as Ceres's EvaluateResidualBlock, summed per term in block order.
TEST(TebProblem, CostPerTermIsCeresResidualBlockCostToTheBit) {
  for (DtLowerBound mode :
       {DtLowerBound::kManifold, DtLowerBound::kParameterBound}) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      Band band = NoisyBand(25, seed);
      Problem p;
      p.start.v = 0.1;
      p.config.robot.max_vel_x = 0.3;
      TebProblem teb(&band, p, {}, mode);
      teb.MakeBandedSolver();
      const std::map<std::string, double> direct = teb.CostPerTerm();
      EXPECT_FALSE(teb.has_ceres_problem());
      std::vector<ceres::ResidualBlockId> ids;
      teb.problem().GetResidualBlocks(&ids);
      EXPECT_TRUE(teb.has_ceres_problem());
      ASSERT_EQ(static_cast<int>(ids.size()), teb.num_residual_blocks());
      std::map<std::string, double> ceres_cost;
      for (size_t b = 0; b < ids.size(); ++b) {
        double c = 0;
        ASSERT_TRUE(teb.problem().EvaluateResidualBlock(ids[b], true, &c,
                                                        nullptr, nullptr));
        ceres_cost[teb.block_term(static_cast<int>(b))] += c;
      }
      ASSERT_EQ(direct.size(), ceres_cost.size());
      for (const auto& [term, c] : ceres_cost) {
        ASSERT_EQ(direct.count(term), 1u) << term;
        EXPECT_EQ(direct.at(term), c) << term << " seed " << seed;
      }
      EXPECT_GT(direct.at("velocity"), 0.0);
    }
  }
}

TEST(TebProblem, ZeroWeightTermsAreSkippedAndEndsHeldConstant) {
  Band band = NoisyBand(10, 3);
  Problem p;
  TebProblem full(&band, p, {}, DtLowerBound::kManifold);
  // 9 intervals: velocity 9, acceleration 10, kinematics 9, forward 9, time 9.
  EXPECT_EQ(full.num_residual_blocks(), 9 + 10 + 9 + 9 + 9);
  EXPECT_TRUE(full.problem().IsParameterBlockConstant(band.poses()[0].data()));
  EXPECT_TRUE(full.problem().IsParameterBlockConstant(band.poses()[9].data()));
  EXPECT_FALSE(full.problem().IsParameterBlockConstant(band.poses()[5].data()));
  p.config.optimization.weight_max_vel_x = 0;
  p.config.optimization.weight_max_vel_theta = 0;
  p.config.optimization.weight_kinematics_forward_drive = 0;
  TebProblem reduced(&band, p, {}, DtLowerBound::kManifold);
  EXPECT_EQ(reduced.num_residual_blocks(), 10 + 9 + 9);
  EXPECT_EQ(reduced.CostPerTerm().count("velocity"), 0u);
}

TEST(TebProblem, TermsFollowTheKinematics) {
  Band band = NoisyBand(6, 4);
  Problem p;
  p.config.robot.kinematics = Kinematics::kCarLike;
  p.config.robot.min_turning_radius = 1.0;
  auto terms = TebProblem(&band, p, {}, DtLowerBound::kManifold).CostPerTerm();
  EXPECT_EQ(terms.count("turning_radius"), 1u);
  EXPECT_EQ(terms.count("forward_drive"), 0u);
  p.config.robot.kinematics = Kinematics::kOmni;
  p.config.robot.max_vel_y = 0.3;
  terms = TebProblem(&band, p, {}, DtLowerBound::kManifold).CostPerTerm();
  EXPECT_EQ(terms.count("kinematics"), 0u);
  EXPECT_EQ(terms.count("turning_radius"), 0u);
}

TEST(SplitFamilies, FromAdmmOptions) {
  AdmmOptions a;
  auto limits = SplitFamilies(a);
  EXPECT_TRUE(limits[static_cast<int>(Family::kVelocity)]);
  EXPECT_TRUE(limits[static_cast<int>(Family::kClearance)]);
  EXPECT_TRUE(limits[static_cast<int>(Family::kTurningRadius)]);
  EXPECT_TRUE(limits[static_cast<int>(Family::kKinematics)]);
  EXPECT_FALSE(limits[static_cast<int>(Family::kForwardDrive)]);
  a.preset = "paper";
  auto paper = SplitFamilies(a);
  EXPECT_TRUE(paper[static_cast<int>(Family::kVelocity)]);
  EXPECT_TRUE(paper[static_cast<int>(Family::kAngularVelocity)]);
  EXPECT_FALSE(paper[static_cast<int>(Family::kAcceleration)]);
  a.split = {"acceleration", "kinematics"};
  auto listed = SplitFamilies(a);
  EXPECT_FALSE(listed[static_cast<int>(Family::kVelocity)]);
  EXPECT_TRUE(listed[static_cast<int>(Family::kAcceleration)]);
  EXPECT_TRUE(listed[static_cast<int>(Family::kKinematics)]);
  EXPECT_STREQ(FamilyName(Family::kDynamicClearance), "dynamic_clearance");
}

// Split components read their state at evaluation time; g(x) recovered from the
// residuals is the constraint value whatever the state; F(x) is the cost of
// everything not split.
TEST(TebProblem, SplitComponentsExposeTheirConstraintValues) {
  Band band = NoisyBand(10, 5);
  Problem p;
  p.config.admm.split = {"velocity", "angular_velocity", "kinematics"};
  SplitState state;
  state.Configure(SplitFamilies(p.config.admm), p.config.admm);
  TebProblem teb(&band, p, {}, DtLowerBound::kManifold, nullptr, &state);
  const auto& split = teb.split_components();
  ASSERT_EQ(split.size(),
            9u * 4 + 9u);  // 9 segments: 4 velocity components, 1 kinematics
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const SplitComponent& c : split) {
    *c.slack = u(rng);
    *c.multiplier = u(rng);
  }
  state.rho = 7.0;
  state.gamma = 3.0;
  std::vector<double> g;
  double objective = 0;
  teb.EvaluateSplit(&g, &objective);
  double al_terms = 0;
  for (size_t k = 0; k < split.size(); ++k) {
    const SplitComponent& c = split[k];
    const double* a = band.pose(c.anchor_pose).data();
    const double* b = band.pose(c.anchor_pose + 1).data();
    double expected;
    if (c.family == Family::kKinematics) {
      EXPECT_TRUE(c.equality);
      expected = NonholonomicResidual(a, b);
    } else {
      double v, w;
      DiffDriveVelocity(a, b, band.dt(c.anchor_pose), &v, &w);
      const double values[4] = {
          v - p.config.robot.max_vel_x, -v - p.config.robot.max_vel_x_backwards,
          w - p.config.robot.max_vel_theta, -w - p.config.robot.max_vel_theta};
      expected = values[c.component];
    }
    EXPECT_NEAR(g[k], expected, 1e-12) << k;
    const double rho = c.equality ? 3.0 : 7.0;
    const double shifted =
        g[k] + (c.equality ? 0.0 : *c.slack) + *c.multiplier / rho;
    al_terms += 0.5 * rho * shifted * shifted;
  }
  // Total Ceres cost = F(x) + sum rho/2 (g + v + eta/rho)^2.
  EXPECT_NEAR(teb.TotalCost(), objective + al_terms, 1e-9 * teb.TotalCost());
  // F(x) holds the unsplit terms: acceleration penalties, forward drive and
  // time.
  double time_cost = 0;
  for (double dt : band.dts()) time_cost += dt * dt;
  EXPECT_GE(objective, time_cost - 1e-12);
  state.rho = 70.0;  // read at evaluation time
  EXPECT_NE(teb.TotalCost(), objective + al_terms);
}

// stats.cost under TEB-VS: every block in its penalty form, the split
// components without their penalty_epsilon margin, whatever rho, the slacks
// and the prices are and whichever phase the plan ended in (so the class
// planner compares bands by their trajectories, not by how far their ADMM
// ramped rho). With every family split (the default but forward drive, whose
// margin is 0), that is classic TEB's cost of the same band at
// penalty_epsilon 0.
TEST(TebProblem, BandCostPerTermPricesTheSplitLimitsWithoutTheirMargin) {
  Band band = NoisyBand(12, 8);
  Problem p;
  p.start.v = 0.1;
  p.config.robot.max_vel_x = 0.3;  // make the velocity penalties bite
  p.config.robot.max_vel_theta = 0.3;
  p.config.optimization.penalty_epsilon = 0.05;
  const std::map<std::string, double> classic =
      TebProblem(&band, p, {}, DtLowerBound::kManifold).CostPerTerm();
  Problem no_margin = p;
  no_margin.config.optimization.penalty_epsilon = 0;
  const std::map<std::string, double> expected =
      TebProblem(&band, no_margin, {}, DtLowerBound::kManifold).CostPerTerm();
  ASSERT_GT(expected.at("velocity"), 0.0);
  ASSERT_GT(classic.at("velocity"), expected.at("velocity") + 0.01);
  SplitState state;
  state.Configure(SplitFamilies(p.config.admm), p.config.admm);
  TebProblem teb(&band, p, {}, DtLowerBound::kManifold, nullptr, &state);
  ASSERT_FALSE(teb.split_components().empty());
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const SplitComponent& c : teb.split_components()) {
    *c.slack = u(rng);
    *c.multiplier = 100 * u(rng);
  }
  for (const bool active : {true, false}) {
    for (const double rho : {10.0, 1e4}) {
      state.rho = state.gamma = rho;
      state.active = active;
      if (active) {
        EXPECT_GT(teb.CostPerTerm().at("velocity"),
                  10 * classic.at("velocity"));
      }
      const std::map<std::string, double> priced = teb.BandCostPerTerm();
      EXPECT_EQ(state.active, active);  // restored
      EXPECT_FALSE(state.no_margin);
      ASSERT_EQ(priced.size(), expected.size());
      for (const auto& [term, c] : expected)
        EXPECT_NEAR(priced.at(term), c, 1e-12 * (1 + c))
            << term << " rho " << rho << " active " << active;
    }
  }
  // The margin of the components not split stays: the angular velocity and
  // acceleration split, the linear ones not.
  p.config.admm.split = {"angular_velocity"};
  state.Configure(SplitFamilies(p.config.admm), p.config.admm);
  TebProblem partial(&band, p, {}, DtLowerBound::kManifold, nullptr, &state);
  const double v = partial.BandCostPerTerm().at("velocity");
  EXPECT_LT(v, classic.at("velocity") - 1e-6);
  EXPECT_GT(v, expected.at("velocity") + 1e-6);
}

// The constraint values from the split residuals, by hand: g = r / sqrt(rho)
// - eta / rho - v, c = r / sqrt(gamma) - zeta / gamma, rows divided by the
// same root; under joint_slack a zero residual reports its bound -eta / rho
// and a zero row.
TEST(SplitState, ConstraintValuesFromResiduals) {
  for (const bool joint : {false, true}) {
    AdmmOptions admm;
    admm.joint_slack = joint;
    admm.rho = 4.0;
    admm.gamma = 9.0;
    SplitState state;
    state.Configure(SplitFamilies(admm), admm);
    const bool split[2] = {true, true};
    const int ineq[2] = {static_cast<int>(Family::kVelocity),
                         static_cast<int>(Family::kVelocity)};
    const int eq[1] = {static_cast<int>(Family::kKinematics)};
    const SplitBinding a =
        state.Bind(2, split, "velocity", false, ineq, 0, -1, 0);
    const SplitBinding b =
        state.Bind(1, split, "kinematics", true, eq, 0, -1, 1);
    EXPECT_EQ(a.slack == nullptr, joint);
    EXPECT_EQ(*a.rho, 4.0);
    EXPECT_EQ(*b.rho, 9.0);
    ASSERT_EQ(state.components().size(), 3u);
    double* slack = state.components()[0].slack;
    slack[0] = 0.5, slack[1] = 0.25;
    a.multiplier[0] = 2.0, a.multiplier[1] = 1.0;
    b.multiplier[0] = 3.0;
    // g = (0.1, -1.0), c = 0.2: the residuals of the split form.
    std::vector<double> r;
    if (joint) {
      r = {2.0 * std::max(0.0, 0.1 + 0.5), 2.0 * std::max(0.0, -1.0 + 0.25),
           3.0 * (0.2 + 3.0 / 9.0)};
    } else {
      r = {2.0 * (0.1 + 0.5 + 0.5), 2.0 * (-1.0 + 0.25 + 0.25),
           3.0 * (0.2 + 3.0 / 9.0)};
    }
    SplitJacobian rows;
    rows.row_start = {0, 1, 2, 3};
    rows.entries = {{0, 2.0 * 0.7}, {1, 2.0 * -0.3}, {2, 3.0 * 1.5}};
    state.ToConstraintValues(&r, &rows);
    EXPECT_NEAR(r[0], 0.1, 1e-15);
    EXPECT_NEAR(r[1], joint ? -0.25 : -1.0, 1e-15);  // joint: its bound
    EXPECT_NEAR(r[2], 0.2, 1e-15);
    EXPECT_NEAR(rows.entries[0].second, 0.7, 1e-15);
    EXPECT_NEAR(rows.entries[1].second, joint ? 0.0 : -0.3, 1e-15);
    EXPECT_NEAR(rows.entries[2].second, 1.5, 1e-15);
    // A new problem on the state forgets the components.
    const int64_t generation = state.generation();
    state.BeginProblem();
    EXPECT_TRUE(state.components().empty());
    EXPECT_EQ(state.generation(), generation + 1);
  }
}

TEST(AttachViaPoints, NearestInnerPoseOrderedOrNot) {
  Band band;
  for (int i = 0; i < 6; ++i) band.poses().emplace_back(i, 0, 0);
  band.dts().assign(5, 0.3);
  // Via-points near poses 4 and 2; the first also near the goal (5) which is
  // never chosen.
  const std::vector<Vec2> vias = {{4.2, 0.1}, {2.1, 0}};
  EXPECT_EQ(AttachViaPoints(band, vias, false), (std::vector<int>{4, 2}));
  EXPECT_EQ(AttachViaPoints(band, vias, true), (std::vector<int>{4, -1}));
  EXPECT_EQ(AttachViaPoints(band, {{-5, 0}}, false),
            (std::vector<int>{1}));  // not the start
}

TEST(DtLowerBoundManifold, NeverCrossesDtMinAndIsLocallyTheIdentity) {
  DtLowerBoundManifold m(0.01);
  double x = 0.3, out, d;
  for (double delta : {-1.0, -0.29, -0.01, 0.0, 0.5}) {
    ASSERT_TRUE(m.Plus(&x, &delta, &out));
    EXPECT_GT(out, 0.01) << delta;
    ASSERT_TRUE(m.Minus(&out, &x, &d));
    EXPECT_NEAR(d, delta, 1e-9 * (1 + std::abs(delta))) << delta;
  }
  const double far = -10.0;
  ASSERT_TRUE(m.Plus(&x, &far, &out));
  EXPECT_GT(out, 0.01);
  const double h = 1e-7, mh = -1e-7;
  double up, down;
  m.Plus(&x, &h, &up);
  m.Plus(&x, &mh, &down);
  EXPECT_NEAR((up - down) / (2 * h), 1.0, 1e-6);  // PlusJacobian = 1
  double jac;
  ASSERT_TRUE(m.PlusJacobian(&x, &jac));
  EXPECT_EQ(jac, 1.0);
}

}  // namespace
}  // namespace tebvs
