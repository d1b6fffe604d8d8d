// TEB-VS: the closed-form updates, and problems where classic TEB visibly
// violates its limits while TEB-VS holds every split family to 1e-4.
#include "admm/admm.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include "admm/admm_coordinator.h"
#include "collision/association.h"
#include "collision/scene.h"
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

// The near-goal rules' guard: a moving obstacle comes towards the start when,
// moving on, its reference point passes within kApproachDistance (plus its
// radius) of the start within kApproachHorizon.
TEST(ApproachesStart, ClosestApproachWithinDistanceAndHorizon) {
  const Pose2 start(1.2, 0.0, 0.0);
  auto approaches = [&](const Obstacle& o) {
    return ApproachesStart(o, start, kApproachDistance, kApproachHorizon);
  };
  Obstacle circle;
  circle.type = Obstacle::Type::kCircle;
  circle.position = {4.5, 0.6};
  circle.radius = 0.25;
  circle.dynamic = true;
  circle.velocity = {-0.35, 0.0};  // homotopy_closing's: 0.6 m off in 9.4 s
  EXPECT_TRUE(approaches(circle));
  circle.velocity = {0.35, 0.0};  // moving away
  EXPECT_FALSE(approaches(circle));
  circle.velocity = {-0.35, 0.0};
  circle.position = {4.5, 2.0};  // passes 2 m off: beyond 1.5 + 0.25
  EXPECT_FALSE(approaches(circle));
  circle.position = {9.0, 40.0};  // 40 m away at 2 cm/s: after 2000 s
  circle.velocity = {0.0, -0.02};
  EXPECT_FALSE(approaches(circle));
  circle.velocity = {0.0, 0.45};  // crossing_scenario's circle ...
  circle.position = {2.5, 2.0};   // ... passed: away
  EXPECT_FALSE(approaches(circle));
  circle.position = {2.5, -2.0};  // not yet: 1.3 m off in 4.4 s
  EXPECT_TRUE(approaches(circle));
  circle.position = {6.0, -2.0};  // crosses 4.8 m ahead
  EXPECT_FALSE(approaches(circle));
  Obstacle segment;  // reference: the midpoint (3, 0)
  segment.type = Obstacle::Type::kSegment;
  segment.start = {3.0, -1.0};
  segment.end = {3.0, 1.0};
  segment.dynamic = true;
  segment.velocity = {-0.5, 0.0};  // at the start in 3.6 s
  EXPECT_TRUE(approaches(segment));
  segment.velocity = {-0.1, 0.0};  // at the start in 18 s, 0.8 m off in 10
  EXPECT_TRUE(approaches(segment));
  segment.velocity = {-0.02, 0.0};  // 1.6 m off after 10 s: beyond 1.5 + 1
  segment.start = {3.0, -0.05};     // (a short segment: size 0.05)
  segment.end = {3.0, 0.05};
  EXPECT_FALSE(approaches(segment));
  segment.start = {3.0, -1.0};  // long: size 1, so 1.6 m is within reach
  segment.end = {3.0, 1.0};
  EXPECT_TRUE(approaches(segment));
  segment.velocity = {0.0, 0.1};  // perpendicular: not closing
  EXPECT_FALSE(approaches(segment));
  Obstacle polygon;  // reference: the vertex mean (0, 3)
  polygon.type = Obstacle::Type::kPolygon;
  polygon.vertices = {{-1.0, 2.0}, {1.0, 2.0}, {1.0, 4.0}, {-1.0, 4.0}};
  polygon.dynamic = true;
  polygon.velocity = {0.0, -0.5};  // passes (0, 0), 1.2 m off, in 6 s
  EXPECT_TRUE(approaches(polygon));
  polygon.velocity = {-0.2, 0.0};  // the start is to its +x: away
  EXPECT_FALSE(approaches(polygon));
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

// The straight initial band of `p`, resized to dt_ref 0.3 s.
Band StraightBand(const Problem& p) {
  Band band;
  band.InitStraight(p.start.pose, p.goal.pose, BandInitOptions::From(p.config));
  band.AutoResize(0.3, 0.1, 3, 500);
  return band;
}

// A split state of `p`'s families at its admm options, for one problem (a
// problem built on a state forgets the previous one's components).
void ConfigureSplit(const Problem& p, SplitState* state) {
  state->Configure(SplitFamilies(p.config.admm), p.config.admm);
}

// One ADMM iteration by hand on `t`, whose component storage holds v, eta and
// zeta: the x-step (continuing the trust region in `lm`), then the closed-form
// updates at t's rho and gamma. Returns the primal residual; `g` gets the
// constraint values at the new x.
double IterateByHand(TebProblem* t, BandedLmOptions* lm,
                     std::vector<double>* g) {
  lm->initial_trust_region_radius =
      std::max(1.0, t->MakeBandedSolver().Solve(*lm).final_trust_region_radius);
  double f = 0, primal = 0;
  t->EvaluateSplit(g, &f);
  const auto& comps = t->split_components();
  for (size_t k = 0; k < comps.size(); ++k) {
    const double gk = (*g)[k];
    if (comps[k].equality) {
      *comps[k].multiplier += t->split_state()->gamma * gk;
      primal = std::max(primal, std::abs(gk));
      continue;
    }
    const InequalityUpdate u = UpdateInequality(
        gk, *comps[k].slack, *comps[k].multiplier, t->split_state()->rho);
    *comps[k].slack = u.slack;
    *comps[k].multiplier = u.multiplier;
    primal = std::max(primal, u.primal);
  }
  return primal;
}

// Classic TEB bends the limits; TEB-VS with its defaults (limit families and
// kinematics split, rho growth) holds every split family to 1e-4 while start
// and goal stay exact.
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
  EXPECT_LE(vs->violations.kinematics, 1e-4);  // split too (equality)
  EXPECT_EQ(vs->trajectory.front().x, p.start.pose.x());
  EXPECT_EQ(vs->trajectory.front().theta, p.start.pose.theta());
  EXPECT_EQ(vs->trajectory.back().x, p.goal.pose.x());
  EXPECT_EQ(vs->trajectory.back().theta, p.goal.pose.theta());
  ASSERT_FALSE(vs->admm_history.empty());
  EXPECT_EQ(vs->stats.admm_iterations,
            static_cast<int>(vs->admm_history.size()));
  for (const AdmmIteration& h : vs->admm_history) {
    EXPECT_GE(h.primal_residual, 0.0);
    EXPECT_GE(h.dual_residual, 0.0);  // rho |dv|, every iteration
    // Boyd's dual residual where the primal test passes (-1: not measured).
    EXPECT_EQ(h.jt_dual_residual >= 0, h.primal_residual <= h.primal_tolerance);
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
                                           "goal_behind.json", "omni.json",
                                           "via_points.json",
                                           "corridor_polygon_robot.json"),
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
// A warm plan starts from the previous plan's multipliers: its first primal
// residual is far below a cold plan's. With warm_rho_growth it restarts the rho
// ramp (scaled multipliers) and meets the limits to 1e-4; by default it keeps
// rho at its initial value with the multipliers carried, 12 iterations of three
// LM iterations each, and ends within 1e-2 (classic TEB: 3e-2 over).
TEST(TebVs, WarmStartCarriesTheMultipliers) {
  for (bool growth : {true, false}) {
    Problem p = Load("examples/straight.json");
    p.method = Method::kTebVs;
    p.config.admm.warm_rho_growth = growth;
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
    const double rho = p.config.admm.rho;
    // LM trials (accepted and rejected) per x-step: one accepted step each
    // with warm_rho_growth, three without.
    double trials = 0;
    for (const AdmmIteration& h : warm->admm_history)
      trials += h.ceres_iterations;
    trials /= static_cast<double>(warm->admm_history.size());
    if (growth) {
      EXPECT_LT(trials, 1.5);
    } else {
      EXPECT_GT(trials, 2.5);
    }
    if (growth) {
      EXPECT_LE(warm->violations.velocity, 1e-4);
      EXPECT_LE(warm->violations.acceleration, 1e-4);
      EXPECT_GT(warm->admm_history.back().rho, rho);
    } else {
      EXPECT_LE(warm->violations.velocity, 1e-2);
      EXPECT_LE(warm->violations.acceleration, 1e-2);
      EXPECT_EQ(static_cast<int>(warm->admm_history.size()),
                p.config.admm.warm_max_iterations);
      for (const AdmmIteration& h : warm->admm_history)
        EXPECT_EQ(h.rho, rho);  // fixed
      // The cold plan (fresh planner) still ramps rho.
      EXPECT_GT(cold->admm_history.back().rho, rho);
      p.method = Method::kTeb;
      Planner classic;
      ASSERT_TRUE(classic.Plan(p).ok());
      StatusOr<Result> classic_warm = classic.Plan(p);
      ASSERT_TRUE(classic_warm.ok());
      EXPECT_LT(warm->violations.velocity,
                0.5 * classic_warm->violations.velocity);
    }
  }
}

// A warm plan of a static scene keeps rho fixed and carries the prices: an
// obstacle that appears on the band (a new scan) starts with no price, and
// after warm_max_iterations the band is still well inside min_obstacle_dist.
// admm.warm_escalation_clearance (default 5e-3 m) goes on with rho growth,
// which helps in part; admm.warm_fallback_clearance (off by default: worse in
// closed loop) plans it again from a fresh band (classic start, rho ramp),
// which clears it.
Problem StraightWithNewObstacle(Planner* planner, Result* first) {
  Problem p = Load("examples/straight.json");
  p.method = Method::kTebVs;
  StatusOr<Result> r = planner->Plan(p);
  EXPECT_TRUE(r.ok());
  if (r.ok()) *first = *r;
  Obstacle o;
  o.type = Obstacle::Type::kCircle;
  o.position = {3.0, 0.0};
  o.radius = 0.2;
  p.obstacles.push_back(o);
  return p;
}

TEST(TebVs, WarmPlanFallsBackToAFreshBandNearANewObstacle) {
  double excess[2] = {0, 0};
  for (int fallback : {0, 1}) {
    Planner planner = MakePlanner();
    Result first;
    Problem p = StraightWithNewObstacle(&planner, &first);
    EXPECT_FALSE(first.stats.warm_fallback);  // a cold plan
    p.config.admm.warm_escalation_clearance = 0.0;
    p.config.admm.warm_fallback_clearance = fallback ? 5e-3 : 0.0;
    StatusOr<Result> warm = planner.Plan(p);
    ASSERT_TRUE(warm.ok());
    excess[fallback] = warm->violations.clearance_at_poses;
    EXPECT_EQ(warm->stats.warm_fallback, fallback == 1);
    if (!fallback) {
      // The warm plan: fixed rho, warm_max_iterations.
      EXPECT_EQ(static_cast<int>(warm->admm_history.size()),
                p.config.admm.warm_max_iterations);
    } else {
      // The fresh band's plan: the classic round, then the ramp.
      EXPECT_GT(warm->admm_history.back().rho, p.config.admm.rho);
      EXPECT_TRUE(warm->feasible);
    }
    // The next plan warm-starts from the band returned.
    StatusOr<Result> next = planner.Plan(p);
    ASSERT_TRUE(next.ok());
    if (fallback) {
      EXPECT_LT(next->violations.clearance_at_poses, 5e-3);
    }
  }
  EXPECT_GT(excess[0], 0.05);
  EXPECT_LT(excess[1], 1e-3);
}

TEST(TebVs, WarmPlanEscalationGrowsRho) {
  double excess[2] = {0, 0};
  for (int escalate : {0, 1}) {
    Planner planner = MakePlanner();
    Result first;
    Problem p = StraightWithNewObstacle(&planner, &first);
    p.config.admm.warm_fallback_clearance = 0.0;
    p.config.admm.warm_escalation_clearance = escalate ? 5e-3 : 0.0;
    StatusOr<Result> warm = planner.Plan(p);
    ASSERT_TRUE(warm.ok());
    excess[escalate] = warm->violations.clearance_at_poses;
    EXPECT_EQ(warm->stats.admm_escalated, escalate == 1);
    const int n = static_cast<int>(warm->admm_history.size());
    if (escalate) {
      EXPECT_EQ(
          n, p.config.admm.max_iterations + p.config.admm.max_extra_iterations);
      EXPECT_GT(warm->admm_history.back().rho, p.config.admm.rho);
    } else {
      EXPECT_EQ(n, p.config.admm.warm_max_iterations);
    }
  }
  // 0.128 -> 0.049 m on this one (docs/design.md).
  EXPECT_LT(excess[1], 0.5 * excess[0]);
}

// admm.warm_escalation_iteration: the escalation's clearance check once that
// many ADMM iterations have run, not only after warm_max_iterations. The
// fixed-rho iterations end there, and rho grows from the next one on.
TEST(TebVs, WarmEscalationIterationEscalatesEarly) {
  for (int k : {0, 6}) {
    Planner planner = MakePlanner();
    Result first;
    Problem p = StraightWithNewObstacle(&planner, &first);
    p.config.admm.warm_fallback_clearance = 0.0;
    p.config.admm.warm_escalation_iteration = k;
    const Result warm = planner.Plan(p).value();
    EXPECT_TRUE(warm.stats.admm_escalated) << k;
    const int fixed = k > 0 ? k : p.config.admm.warm_max_iterations;
    ASSERT_GT(static_cast<int>(warm.admm_history.size()), fixed + 1) << k;
    for (int i = 0; i < fixed; ++i) {
      EXPECT_EQ(warm.admm_history[i].rho, p.config.admm.rho) << k << " " << i;
    }
    // The first escalated iteration runs at rho or the carried jump (none
    // here: the band's first escalation), the next at a grown rho.
    EXPECT_GT(warm.admm_history[fixed + 1].rho, p.config.admm.rho) << k;
  }
}

// admm.warm_rho_decay: after a ramped plan (cold, rho 10 -> 10^4) a fixed-rho
// warm plan starts at max(rho, decay * the last plan's rho) with the
// multipliers unscaled. Repeated plans of examples/obstacles.json from one
// start: with the old rule (0: rho back at 10, multipliers scaled to it) the
// first warm plan leaves the split clearance more than 5e-3 m inside
// min_obstacle_dist and escalates (35 iterations, rho grown again); with 0.5
// it starts at 5000, needs no escalation (warm_max_iterations), holds the
// clearance, and the next plan starts at 2500 (rho decays, it does not
// ratchet).
TEST(TebVs, WarmRhoDecayCarriesThePricesOfARampedPlan) {
  for (double decay : {0.0, 0.5}) {
    Problem p = Load("examples/obstacles.json");
    p.method = Method::kTebVs;
    p.config.admm.warm_rho_decay = decay;
    const AdmmOptions& o = p.config.admm;
    Planner planner = MakePlanner();
    StatusOr<Result> cold = planner.Plan(p);
    ASSERT_TRUE(cold.ok());
    const double ramped = cold->admm_history.back().rho;
    ASSERT_EQ(ramped, o.rho * o.max_rho_factor);
    StatusOr<Result> warm = planner.Plan(p);
    ASSERT_TRUE(warm.ok());
    if (decay == 0.0) {
      EXPECT_TRUE(warm->stats.admm_escalated);
      EXPECT_EQ(warm->admm_history.front().rho, o.rho);
      EXPECT_GT(static_cast<int>(warm->admm_history.size()),
                o.warm_max_iterations);
      continue;
    }
    EXPECT_FALSE(warm->stats.admm_escalated);
    EXPECT_EQ(static_cast<int>(warm->admm_history.size()),
              o.warm_max_iterations);
    for (const AdmmIteration& h : warm->admm_history)
      EXPECT_EQ(h.rho, decay * ramped);  // fixed within the plan
    EXPECT_LT(warm->violations.clearance_at_poses, 1e-3);
    EXPECT_LT(warm->violations.velocity, 1e-3);
    EXPECT_LT(warm->violations.acceleration, 1e-3);
    StatusOr<Result> next = planner.Plan(p);
    ASSERT_TRUE(next.ok());
    EXPECT_FALSE(next->stats.admm_escalated);
    EXPECT_EQ(next->admm_history.front().rho, decay * decay * ramped);
    EXPECT_LT(next->violations.clearance_at_poses, 1e-3);
  }
}

// admm.warm_escalation_rho_carry: an escalating warm plan starts its ramp at
// that fraction of the rho the band's last escalated plan ended at, instead of
// doubling from rho. Repeated plans of examples/narrow_gap.json from one
// start: the third and the fourth escalate; the fourth's first escalated
// iteration runs at 5000 with 0.5 (at 10 with 0, then 20, 40, ...), it needs
// fewer iterations (26 against 34), and both hold the clearance.
TEST(TebVs, WarmEscalationStartsAtTheLastEscalationsRho) {
  int iterations[2] = {0, 0};
  for (int carry : {0, 1}) {
    Problem p = Load("examples/narrow_gap.json");
    p.method = Method::kTebVs;
    p.config.admm.warm_escalation_rho_carry = carry ? 0.5 : 0.0;
    const AdmmOptions& o = p.config.admm;
    Planner planner = MakePlanner();
    std::vector<Result> escalated;
    for (int call = 0; call < 4; ++call) {
      StatusOr<Result> r = planner.Plan(p);
      ASSERT_TRUE(r.ok());
      if (r->stats.admm_escalated) escalated.push_back(*r);
    }
    ASSERT_EQ(escalated.size(), 2u);
    const Result& second = escalated[1];
    ASSERT_GT(static_cast<int>(second.admm_history.size()),
              o.warm_max_iterations);
    // The iterations before the escalation keep rho fixed at its initial
    // value; the first escalated one runs at the carried or the initial rho.
    EXPECT_EQ(second.admm_history[o.warm_max_iterations - 1].rho, o.rho);
    const double first_escalated =
        second.admm_history[o.warm_max_iterations].rho;
    if (carry) {
      EXPECT_EQ(first_escalated, 0.5 * escalated[0].admm_history.back().rho);
    } else {
      EXPECT_LE(first_escalated, 2 * o.rho);
    }
    EXPECT_LT(second.violations.clearance_at_poses, 1e-3);
    iterations[carry] = static_cast<int>(second.admm_history.size());
    if (!carry) continue;
    // A fresh band forgets the carried rho: after Reset() the first
    // escalation ramps from the initial rho again.
    planner.Reset();
    std::vector<Result> again;
    for (int call = 0; call < 4; ++call) {
      StatusOr<Result> r = planner.Plan(p);
      ASSERT_TRUE(r.ok());
      if (r->stats.admm_escalated) again.push_back(*r);
    }
    ASSERT_FALSE(again.empty());
    ASSERT_GT(static_cast<int>(again[0].admm_history.size()),
              o.warm_max_iterations);
    EXPECT_LE(again[0].admm_history[o.warm_max_iterations].rho, 2 * o.rho);
  }
  EXPECT_LT(iterations[1], iterations[0] - 4);
}

// A perceived obstacle list is rebuilt and reordered every cycle: the carried
// prices of static obstacles follow the obstacle, not its index. Two
// planners plan `p`, step along the band as in closed loop and plan again,
// one with the obstacle list reversed: the same warm plan.
void ExpectReorderedWarmPlanIsTheSame(Problem p) {
  p.method = Method::kTebVs;
  Planner same = MakePlanner(), reordered = MakePlanner();
  ASSERT_TRUE(same.Plan(p).ok());
  ASSERT_TRUE(reordered.Plan(p).ok());
  p.start.pose = same.band().pose(2);
  StatusOr<Result> a = same.Plan(p);
  std::reverse(p.obstacles.begin(), p.obstacles.end());
  StatusOr<Result> r = reordered.Plan(p);
  ASSERT_TRUE(a.ok() && r.ok());
  ASSERT_EQ(a->admm_history.size(), r->admm_history.size());
  EXPECT_NEAR(a->admm_history.front().primal_residual,
              r->admm_history.front().primal_residual, 1e-9);
  ASSERT_EQ(a->trajectory.size(), r->trajectory.size());
  for (size_t i = 0; i < a->trajectory.size(); ++i) {
    EXPECT_NEAR(a->trajectory[i].x, r->trajectory[i].x, 1e-6);
    EXPECT_NEAR(a->trajectory[i].y, r->trajectory[i].y, 1e-6);
  }
}

// examples/obstacles.json (four obstacles of every kind; matched by index,
// the prices landed on other obstacles).
TEST(TebVs, CarriedPricesFollowReorderedObstacles) {
  Problem p = Load("examples/obstacles.json");
  ASSERT_GE(p.obstacles.size(), 3u);
  ExpectReorderedWarmPlanIsTheSame(p);
}

// Costmap-like cells 0.05 m apart (within the place match of one another):
// each carried price goes to the cell nearest in place, not to whichever
// neighbour comes first.
TEST(TebVs, CarriedPricesFollowReorderedCells) {
  Problem p = Load("examples/straight.json");
  for (int i = 0; i < 8; ++i) {
    Obstacle o;
    o.position = {1.8 + 0.05 * i, 0.55};
    p.obstacles.push_back(o);
  }
  ExpectReorderedWarmPlanIsTheSame(p);
}

// With a moving obstacle near the band the carried prices are stale (every
// prediction moves the constraints): warm plans keep restarting the rho ramp.
// One that stays clear of the band (here: the crossing circle 4 m farther
// away and moving away) has nothing stale to carry: warm plans keep rho fixed,
// as in a static scene, and run warm_max_iterations.
// `p` planned cold, then warm from the band's second pose: the warm plan's
// ADMM history.
std::vector<AdmmIteration> WarmHistoryAfterOneStep(Problem p) {
  Planner planner = MakePlanner();
  EXPECT_TRUE(planner.Plan(p).ok());
  p.start.pose = planner.band().pose(1);
  StatusOr<Result> warm = planner.Plan(p);
  EXPECT_TRUE(warm.ok());
  return warm.ok() ? warm->admm_history : std::vector<AdmmIteration>{};
}

TEST(TebVs, WarmPlansWithMovingObstaclesNearTheBandKeepTheRamp) {
  for (bool far : {false, true}) {
    Problem p = Load("examples/crossing_obstacle.json");
    p.method = Method::kTebVs;
    ASSERT_EQ(p.obstacles.size(), 1u);
    if (far) {
      p.obstacles[0].position.y -= 4.0;
      p.obstacles[0].velocity.y = -p.obstacles[0].velocity.y;
    }
    const std::vector<AdmmIteration> h = WarmHistoryAfterOneStep(p);
    ASSERT_FALSE(h.empty());
    if (far) {
      EXPECT_EQ(h.back().rho, p.config.admm.rho);
      EXPECT_EQ(static_cast<int>(h.size()), p.config.admm.warm_max_iterations);
    } else {
      EXPECT_GT(h.back().rho, p.config.admm.rho);
    }
  }
  // Without include_dynamic_obstacles the moving circle is static in each
  // plan's scene (where it is now), yet it moves from plan to plan: near the
  // band, warm plans ramp all the same.
  Problem p = Load("examples/crossing_obstacle.json");
  p.method = Method::kTebVs;
  p.config.obstacles.include_dynamic_obstacles = false;
  p.obstacles[0].position = {2.5, 0.6};
  const std::vector<AdmmIteration> h = WarmHistoryAfterOneStep(p);
  ASSERT_FALSE(h.empty());
  EXPECT_GT(h.back().rho, p.config.admm.rho);
}

// Three ADMM iterations on one problem re-solved after each multiplier update,
// against the same iterations with the problem rebuilt from scratch every time:
// the same bands to 1e-9.
TEST(TebVs, ResolvingEqualsRebuilding) {
  Problem p = Load("examples/paper_case.json");
  SplitState kept_state, fresh_state;
  ConfigureSplit(p, &kept_state);
  ConfigureSplit(p, &fresh_state);
  const Band init = StraightBand(p);
  BandedLmOptions lm_kept, lm_fresh;
  auto iterate = [&](TebProblem* t, BandedLmOptions* lm,
                     std::vector<double>* slack, std::vector<double>* eta) {
    t->split_state()->rho = 10.0;
    const auto& comps = t->split_components();
    for (size_t k = 0; k < comps.size(); ++k) {
      *comps[k].slack = (*slack)[k];
      *comps[k].multiplier = (*eta)[k];
    }
    std::vector<double> g;
    IterateByHand(t, lm, &g);
    for (size_t k = 0; k < comps.size(); ++k) {
      (*slack)[k] = *comps[k].slack;
      (*eta)[k] = *comps[k].multiplier;
    }
  };
  Band a = init, b = init;
  TebProblem kept(&a, p, {}, DtLowerBound::kManifold, nullptr, &kept_state);
  const size_t n = kept.split_components().size();
  ASSERT_GT(n, 100u);
  std::vector<double> sa(n, 0.0), ea(n, 0.0), sb(n, 0.0), eb(n, 0.0);
  for (int it = 0; it < 3; ++it) {
    iterate(&kept, &lm_kept, &sa, &ea);
    TebProblem fresh(&b, p, {}, DtLowerBound::kManifold, nullptr, &fresh_state);
    iterate(&fresh, &lm_fresh, &sb, &eb);
  }
  for (int i = 0; i < a.num_poses(); ++i) {
    EXPECT_NEAR(a.pose(i).x(), b.pose(i).x(), 1e-9);
    EXPECT_NEAR(a.pose(i).theta(), b.pose(i).theta(), 1e-9);
  }
  for (size_t k = 0; k < n; ++k) EXPECT_NEAR(ea[k], eb[k], 1e-9);
}

// The paper's Lemma 1: L(x, v, eta, zeta) does not increase from one iteration
// to the next when rho e_c^2 + gamma e_p^2 > e_x, i.e. when rho and gamma are
// large against the curvature of the objective. Straight drive without
// obstacles with rho fixed at 1000 (rho_growth off: growing rho raises L by
// construction), a fixed band (teb_autosize off: resizing changes the
// problem) and x-steps of 5 iterations (the lemma assumes the x-step
// minimizes). The constants of the condition hold near the solution, so L is
// compared from the first iterate whose primal residual is below 1e-2 on.
TEST(TebVs, AugmentedLagrangianDoesNotIncreaseUnderThePapersCondition) {
  Problem p = Load("examples/straight.json");
  p.method = Method::kTebVs;
  p.config.trajectory.teb_autosize = false;
  p.config.admm.rho_growth = false;
  p.config.admm.rho = 1000.0;
  p.config.admm.x_step_iterations = 5;
  p.config.admm.max_iterations = 20;
  // ADMM from the initial band, every round split: what the lemma is about.
  // (From the classic round's band L rose in 4 of the last iterations.)
  p.config.admm.classic_start = false;
  StatusOr<Result> r = MakePlanner().Plan(p);
  ASSERT_TRUE(r.ok());
  const auto& h = r->admm_history;
  size_t first = 0;
  while (first < h.size() && h[first].primal_residual >= 1e-2) ++first;
  ASSERT_LE(first, 6u);  // the neighbourhood is reached early
  ASSERT_GE(h.size() - first, 10u);
  for (size_t i = first + 1; i < h.size(); ++i) {
    EXPECT_LE(h[i].augmented_lagrangian,
              h[i - 1].augmented_lagrangian +
                  1e-9 * std::abs(h[i - 1].augmented_lagrangian))
        << "iteration " << h[i].iteration;
  }
  EXPECT_LT(h.back().augmented_lagrangian, h[first].augmented_lagrangian);
  EXPECT_LE(r->violations.velocity, 1e-4);
}

// At the end of the iteration on a fixed band (x-steps of 5 iterations, rho
// 1000): every multiplier is >= 0, and complementary slackness holds: a
// constraint with a positive multiplier is active (g ~ 0), one that is clearly
// inactive has a zero multiplier.
TEST(TebVs, ComplementarySlacknessAtTheEnd) {
  Problem p = Load("examples/paper_case.json");
  SplitState state;
  ConfigureSplit(p, &state);
  Band band = StraightBand(p);
  TebProblem t(&band, p, {}, DtLowerBound::kManifold, nullptr, &state);
  const double rho = 1000.0;
  t.split_state()->rho = rho;
  // Fixed rho and gamma (no growth): at gamma 4000 (the default) the
  // kinematics equality ends at 1.4e-4 after 100 iterations, at 2000 below
  // 1e-4, where the multipliers have settled.
  t.split_state()->gamma = 2000.0;
  const auto& comps = t.split_components();
  std::vector<double> g;
  double f = 0;
  t.EvaluateSplit(&g, &f);
  for (size_t k = 0; k < comps.size(); ++k) {
    *comps[k].slack = comps[k].equality ? 0.0 : std::max(0.0, -g[k]);
    *comps[k].multiplier = 0.0;
  }
  BandedLmOptions lm;
  double primal = 0;
  for (int it = 0; it < 100; ++it) primal = IterateByHand(&t, &lm, &g);
  int active = 0;
  EXPECT_LE(primal, 1e-4);
  double max_eta = 0, worst = 0;
  for (size_t k = 0; k < comps.size(); ++k) {
    if (comps[k].equality) continue;
    const double eta = *comps[k].multiplier;
    ASSERT_GE(eta, 0.0);
    max_eta = std::max(max_eta, eta);
    worst = std::max(worst, std::abs(eta * g[k]));
    if (eta > 1e-3) ++active;
    if (g[k] < -1e-2) {
      EXPECT_EQ(eta, 0.0) << comps[k].term;
    }
  }
  EXPECT_GT(active, 5);  // the velocity limit binds on the straight part
  EXPECT_GT(max_eta, 1e-2);
  EXPECT_LE(worst, 1e-4 * std::max(1.0, max_eta));
  std::printf(
      "complementary slackness: max |eta g| %.2e, max eta %.3f, %d active\n",
      worst, max_eta, active);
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

void ExpectSameTrajectory(const Result& a, const Result& b) {
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].x, b.trajectory[i].x);
    EXPECT_EQ(a.trajectory[i].y, b.trajectory[i].y);
    EXPECT_EQ(a.trajectory[i].theta, b.trajectory[i].theta);
    EXPECT_EQ(a.trajectory[i].t, b.trajectory[i].t);
  }
  EXPECT_EQ(a.status, b.status);
}

// Two planners in two threads, classic TEB on a problem with obstacles and
// TEB-VS on another, each planning repeatedly (cold and warm): the same bands
// as single-threaded runs, bit for bit. CI runs this under ThreadSanitizer
// (scripts/sanitize.sh).
TEST(Threads, ClassicAndTebVsInTwoThreadsMatchSingleThreadedRuns) {
  Problem classic = Load("examples/corridor_polygon_robot.json");
  classic.method = Method::kTeb;
  Problem vs = Load("examples/paper_case.json");
  vs.method = Method::kTebVs;
  auto run = [](const Problem& p, std::vector<Result>* out) {
    for (int i = 0; i < 4; ++i) {
      Planner planner = MakePlanner();  // cold, then a warm re-plan
      out->push_back(*planner.Plan(p));
      out->push_back(*planner.Plan(p));
    }
  };
  std::vector<Result> ref_classic, ref_vs, out_classic, out_vs;
  run(classic, &ref_classic);
  run(vs, &ref_vs);
  std::thread t1(run, std::cref(classic), &out_classic);
  std::thread t2(run, std::cref(vs), &out_vs);
  t1.join();
  t2.join();
  ASSERT_EQ(out_classic.size(), ref_classic.size());
  ASSERT_EQ(out_vs.size(), ref_vs.size());
  for (size_t i = 0; i < ref_classic.size(); ++i) {
    ExpectSameTrajectory(out_classic[i], ref_classic[i]);
    ExpectSameTrajectory(out_vs[i], ref_vs[i]);
  }
  EXPECT_EQ(ref_vs[0].method, Method::kTebVs);
  EXPECT_FALSE(ref_vs[0].admm_history.empty());
}

// A TEB-VS plan among obstacles: collision-free and 0.15 m clear (their
// min_obstacle_dist is 0.2), the split clearance within `at_poses` of it at
// the poses, and the acceleration within `limits`, velocity and kinematics
// within 1e-4.
void ExpectClearWithinLimits(const Result& r, double limits,
                             double at_poses = 1e-4) {
  EXPECT_TRUE(r.feasible) << r.message;
  EXPECT_NE(r.status, PlanStatus::kInfeasible);
  ASSERT_TRUE(r.min_clearance.has_value());
  EXPECT_GT(*r.min_clearance, 0.15);
  EXPECT_LE(r.violations.clearance_at_poses, at_poses);
  EXPECT_LE(r.violations.velocity, 1e-4);
  EXPECT_LE(r.violations.acceleration, limits);
  EXPECT_LE(r.violations.kinematics, 1e-4);
}

// A cold plan with obstacles near the band runs its first round classic, then
// splits. Splitting from the initial band let the band of
// examples/obstacles.json cross the end of its segment obstacle (status
// infeasible, 0.09 m deep).
TEST(TebVs, ColdPlanWithObstaclesStaysClear) {
  Problem p = Load("examples/obstacles.json");
  p.method = Method::kTebVs;
  const Result r = MakePlanner().Plan(p).value();
  ExpectClearWithinLimits(r, 1e-3);
  // The split clearance holds at the poses, where its constraints act; the
  // straight interpolation between two poses 0.3 m apart cuts up to 8 mm
  // deeper.
  EXPECT_LE(r.violations.clearance, 1e-2);
  EXPECT_EQ(r.stats.outer_iterations,
            p.config.optimization.no_outer_iterations);
}

// The classic phase and the split rounds of a cold plan share one problem
// when the band keeps its size: the split components evaluate their penalty
// form while the state is inactive, and the switch only activates it (the
// problem used to be rebuilt there: 2 builds).
TEST(TebVs, ClassicToSplitSwitchKeepsTheProblem) {
  Problem p = Load("examples/straight.json");
  p.method = Method::kTebVs;
  p.config.trajectory.teb_autosize = false;
  ASSERT_TRUE(p.config.admm.classic_start);
  const Result r = MakePlanner().Plan(p).value();
  EXPECT_EQ(r.stats.problem_builds, 1);
  EXPECT_GT(r.stats.admm_iterations, 0);
  // The classic round ran on the penalty form of every component: step for
  // step it is classic TEB's first round (both on the banded solver).
  Problem classic = p;
  classic.method = Method::kTeb;
  const Result c = MakePlanner().Plan(classic).value();
  std::vector<double> vs_round0, teb_round0;
  for (const SolverIteration& s : r.solver_history)
    if (s.round == 0) vs_round0.push_back(s.cost);
  for (const SolverIteration& s : c.solver_history)
    if (s.round == 0) teb_round0.push_back(s.cost);
  ASSERT_GE(vs_round0.size(), 2u);
  ASSERT_EQ(vs_round0.size(), teb_round0.size());
  for (size_t i = 0; i < vs_round0.size(); ++i)
    EXPECT_DOUBLE_EQ(vs_round0[i], teb_round0[i]) << i;
  // Then the split rounds hold the limits classic TEB bends.
  EXPECT_GT(c.violations.velocity, 1e-2);
  EXPECT_LE(r.violations.velocity, 1e-4);
  EXPECT_LE(r.violations.acceleration, 1e-3);
  EXPECT_LE(r.violations.kinematics, 1e-4);
}

// The crossing obstacle of examples/crossing_obstacle.json: a cold TEB-VS
// plan stays classic while the band's time stamps settle (the band learns to
// wait), then splits; the result is collision-free at every sample and meets
// every split limit. Splitting while the stamps still moved pushed the band in
// front of the obstacle (0.42 m deep, ADMM diverging at rho 1e4).
TEST(TebVs, CrossingMovingObstacleIsWaitedFor) {
  Problem p = Load("examples/crossing_obstacle.json");
  p.method = Method::kTebVs;
  const Result r = MakePlanner().Plan(p).value();
  // The split clearance holds at the time stamps the obstacle was predicted
  // at; the last round moves them a little (within dt_hysteresis), so at the
  // returned stamps the poses come up to 0.03 m inside min_obstacle_dist.
  ExpectClearWithinLimits(r, 1e-4, 0.05);
  for (const TrajectoryPoint& q : r.trajectory) {
    // Not at the crossing while the obstacle's centre is within 0.7 m of the
    // line (its radius, the robot's and min_obstacle_dist).
    const double obstacle_y = -2.5 + 0.45 * q.t;
    if (std::abs(obstacle_y) < 0.7) {
      EXPECT_GT(std::abs(q.x - 2.5), 0.5) << q.t;
    }
  }
}

// Re-predicting in place gives the problem a rebuild at the new stamps would:
// the same g(x) and objective, for a band whose intervals all changed.
TEST(TebProblem, RepredictEqualsRebuildingAtTheNewStamps) {
  Problem p = Load("examples/crossing_obstacle.json");
  p.method = Method::kTebVs;
  Planner planner = MakePlanner();
  ASSERT_TRUE(planner.Plan(p).ok());
  Band band = planner.band();
  const std::shared_ptr<const CollisionScene> scene =
      CollisionScene::Build(p).value();
  const Footprint footprint = Footprint::From(p.config.robot.footprint);
  const std::vector<std::vector<int>> assoc =
      AssociateObstacles(*scene, footprint, band, p.config.obstacles);
  ObstacleTerms terms;
  terms.scene = scene.get();
  terms.footprint = &footprint;
  terms.association = &assoc;
  terms.stamps = band.TimeStamps();
  SplitState kept_state, built_state, stale_state, none_state;
  for (SplitState* s : {&kept_state, &built_state, &stale_state, &none_state})
    ConfigureSplit(p, s);
  const std::vector<int> via = AttachViaPoints(band, p.via_points, true);
  TebProblem kept(&band, p, via, DtLowerBound::kManifold, &terms, &kept_state);
  for (double& dt : band.dts()) dt *= 1.3;  // every stamp moves
  EXPECT_TRUE(kept.Repredict(band.TimeStamps()));
  std::vector<double> g_kept, g_built;
  double f_kept = 0, f_built = 0;
  kept.EvaluateSplit(&g_kept, &f_kept);
  Band copy = band;
  ObstacleTerms later = terms;
  later.stamps = copy.TimeStamps();
  TebProblem built(&copy, p, via, DtLowerBound::kManifold, &later,
                   &built_state);
  built.EvaluateSplit(&g_built, &f_built);
  ASSERT_EQ(g_kept.size(), g_built.size());
  int moved = 0;  // components whose value the re-prediction changed
  std::vector<double> g_stale;
  double f_stale = 0;
  for (size_t k = 0; k < g_kept.size(); ++k) {
    EXPECT_DOUBLE_EQ(g_kept[k], g_built[k]) << k;
  }
  EXPECT_DOUBLE_EQ(f_kept, f_built);
  // Without it the obstacle terms still see the old prediction.
  TebProblem stale(&band, p, via, DtLowerBound::kManifold, &terms,
                   &stale_state);
  stale.EvaluateSplit(&g_stale, &f_stale);
  for (size_t k = 0; k < g_kept.size(); ++k)
    moved += std::abs(g_stale[k] - g_kept[k]) > 1e-6;
  EXPECT_GT(moved, 0);
  // Nothing to predict without moving obstacles.
  Problem still = Load("examples/obstacles.json");
  Band sb = band;
  TebProblem none(&sb, still, {}, DtLowerBound::kManifold, nullptr,
                  &none_state);
  EXPECT_FALSE(none.Repredict(sb.TimeStamps()));
}

// TEB-VS holds the split clearance of a crossing obstacle at the returned
// stamps because it re-predicts before every x-step; once per round, the
// band's re-timing leaves it 0.026 m inside min_obstacle_dist.
TEST(TebVs, RepredictionHoldsTheClearanceOfACrossingObstacle) {
  Problem p = Load("examples/crossing_obstacle.json");
  p.method = Method::kTebVs;
  const Result on = MakePlanner().Plan(p).value();
  EXPECT_LE(on.violations.clearance_at_poses, 1e-3);
  p.config.admm.repredict_moving_obstacles = false;
  const Result off = MakePlanner().Plan(p).value();
  EXPECT_GT(off.violations.clearance_at_poses, 1e-2);
}

// Rounds are never added after a split round: its ADMM iterations are spent,
// and a further round resized the band and returned it unoptimized (a faster
// crossing obstacle, or more extra rounds allowed, ended 0.19-0.20 m/s^2 over
// the acceleration limit).
TEST(TebVs, NoRoundAfterTheSplitRound) {
  for (int extra : {4, 10}) {
    for (double speed : {0.45, 0.6}) {
      Problem p = Load("examples/crossing_obstacle.json");
      p.method = Method::kTebVs;
      p.obstacles[0].velocity.y = speed;
      p.config.obstacles.dynamic_obstacle_extra_rounds = extra;
      const Result r = MakePlanner().Plan(p).value();
      EXPECT_TRUE(r.feasible) << extra << " " << speed;
      EXPECT_LE(r.violations.acceleration, 1e-4) << extra << " " << speed;
      EXPECT_LE(r.violations.velocity, 1e-4) << extra << " " << speed;
    }
  }
}

// A circle on the straight line and no initial_path: TEB-VS's cold band starts
// along the detour search's path too, passes the circle and meets its limits.
TEST(TebVs, ObstacleOnTheLinePassedWithoutInitialPath) {
  StatusOr<Problem> parsed = ParseProblem(
      R"({"start": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 4, "y": 0, "theta": 0},
          "robot": {"footprint": {"type": "circle", "radius": 0.2}, "max_vel_x": 0.5,
                    "max_vel_theta": 1.0, "acc_lim_x": 0.5, "acc_lim_theta": 1.0},
          "obstacles": [{"type": "circle", "center": [2.0, 0.0], "radius": 0.3}],
          "obstacle_options": {"min_obstacle_dist": 0.2, "inflation_dist": 0.35},
          "method": "teb_vs"})");
  ASSERT_TRUE(parsed.ok()) << parsed.status().message();
  ExpectClearWithinLimits(MakePlanner().Plan(*parsed).value(), 1e-4);
}

// The two examples whose split families end above 1e-4 after max_iterations
// (20; car_like_turn's kinematics 1.4e-3, obstacles' acceleration 3.9e-4 with
// gamma 2000) meet every limit with the default max_extra_iterations: the
// last round goes on while the primal residual is above its tolerance.
// Every split family (and the clearance at the poses, the case with
// obstacles) within `tol` of its bound.
void ExpectSplitFamiliesWithin(const Violations& v, double tol) {
  EXPECT_LE(v.velocity, tol);
  EXPECT_LE(v.angular_velocity, tol);
  EXPECT_LE(v.acceleration, tol);
  EXPECT_LE(v.angular_acceleration, tol);
  EXPECT_LE(v.turning_radius, tol);
  EXPECT_LE(v.kinematics, tol);
  EXPECT_LE(v.clearance_at_poses, tol);
}

class TebVsExtraIterationsTest : public ::testing::TestWithParam<const char*> {
};

TEST_P(TebVsExtraIterationsTest, EverySplitFamilyWithin1e4) {
  Problem p = Load(std::string("examples/") + GetParam());
  p.method = Method::kTebVs;
  const Result r = MakePlanner().Plan(p).value();
  ExpectSplitFamiliesWithin(r.violations, 1e-4);
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.trajectory.front().x, p.start.pose.x());
  EXPECT_EQ(r.trajectory.back().x, p.goal.pose.x());
  EXPECT_EQ(r.trajectory.back().theta, p.goal.pose.theta());
  // It took more than max_iterations, stopped once the primal residual was
  // met, and within the extra budget.
  const int n = static_cast<int>(r.admm_history.size());
  EXPECT_GT(n, p.config.admm.max_iterations);
  EXPECT_LT(n,
            p.config.admm.max_iterations + p.config.admm.max_extra_iterations);
  EXPECT_LE(r.admm_history.back().primal_residual,
            p.config.admm.primal_tolerance);
  EXPECT_GT(r.admm_history[n - 2].primal_residual,
            p.config.admm.primal_tolerance);
  EXPECT_EQ(r.status, PlanStatus::kIterationLimit);  // dual not met
}

INSTANTIATE_TEST_SUITE_P(Examples, TebVsExtraIterationsTest,
                         ::testing::Values("car_like_turn.json",
                                           "obstacles.json"));

// admm.extra_iterations_on_excess: a cold plan's extra iterations wait for
// the limits themselves, not for the primal residual |g + v|. On
// examples/obstacles.json every split family is within 1e-4 after
// max_iterations, while the primal residual is still above its tolerance
// (an inactive limit's price draining, docs/design.md "Extra iterations"):
// the old rule runs 5 more iterations, the excess rule stops at
// max_iterations with the limits held all the same. Warm plans (an escalated
// one goes on with rho growth and extra iterations too) keep the old rule.
TEST(TebVs, ExtraIterationsOnExcessStopOnceTheLimitsHold) {
  int iterations[2] = {0, 0};
  std::vector<AdmmIteration> warm_history[2];
  for (int on_excess : {0, 1}) {
    Problem p = Load("examples/obstacles.json");
    p.method = Method::kTebVs;
    p.config.admm.extra_iterations_on_excess = on_excess == 1;
    const Result r = MakePlanner().Plan(p).value();
    ExpectSplitFamiliesWithin(r.violations, 1e-4);
    iterations[on_excess] = static_cast<int>(r.admm_history.size());
    if (on_excess) {
      // Stopped with the primal residual still above its tolerance.
      EXPECT_GT(r.admm_history.back().primal_residual,
                p.config.admm.primal_tolerance);
    } else {
      EXPECT_LE(r.admm_history.back().primal_residual,
                p.config.admm.primal_tolerance);
    }
    // Escalated warm plans keep the old rule: reference_B's third plan from
    // one start (its warm plans escalate, docs/design.md "Speed"), after the
    // same two plans. With the excess rule it would stop at max_iterations.
    StatusOr<Problem> b = ParseProblem(
        R"({"start": {"x": 2, "y": 5, "theta": 3.141592653589793},
            "goal": {"x": 9, "y": 5, "theta": 0},
            "robot": {"footprint": {"type": "point"}, "max_vel_x": 0.5,
                      "max_vel_x_backwards": 0.2, "max_vel_theta": 1.0,
                      "acc_lim_x": 0.5, "acc_lim_theta": 1.0},
            "obstacle_options": {"min_obstacle_dist": 0.2},
            "obstacles": [{"type": "point", "position": [3.5, 5.1]},
                          {"type": "point", "position": [4.7, 4.9]},
                          {"type": "point", "position": [5.9, 5.1]},
                          {"type": "point", "position": [7.1, 4.9]},
                          {"type": "point", "position": [8.2, 5.05]}],
            "method": "teb_vs"})");
    ASSERT_TRUE(b.ok()) << b.status().message();
    Planner planner = MakePlanner();
    (void)planner.Plan(*b).value();
    (void)planner.Plan(*b).value();
    b->config.admm.extra_iterations_on_excess = on_excess == 1;
    const Result warm = planner.Plan(*b).value();
    EXPECT_TRUE(warm.stats.admm_escalated);
    warm_history[on_excess] = warm.admm_history;
  }
  EXPECT_GT(static_cast<int>(warm_history[0].size()), 20);
  EXPECT_EQ(iterations[1], 20);  // max_iterations
  EXPECT_GT(iterations[0], 20);
  EXPECT_LT(iterations[0], 40);
  ASSERT_EQ(warm_history[0].size(), warm_history[1].size());
  ASSERT_FALSE(warm_history[0].empty());
  for (size_t i = 0; i < warm_history[0].size(); ++i) {
    EXPECT_EQ(warm_history[0][i].primal_residual,
              warm_history[1][i].primal_residual);
    EXPECT_EQ(warm_history[0][i].rho, warm_history[1][i].rho);
  }
}

// The stopping rules: max_iterations without extra iterations; converged at
// the first iteration where both residuals are below their tolerances;
// time_limit under a budget.
// The stopping test reads the tolerances recorded in the history: converged
// exactly when primal <= primal_tolerance and, where the Jacobian was
// evaluated, dual residual and stationarity <= dual_tolerance.
TEST(TebVs, StoppingRules) {
  Problem p = Load("examples/car_like_turn.json");
  p.method = Method::kTebVs;
  p.config.admm.max_extra_iterations = 0;
  Result r = MakePlanner().Plan(p).value();
  EXPECT_EQ(r.status, PlanStatus::kIterationLimit);
  EXPECT_EQ(static_cast<int>(r.admm_history.size()),
            p.config.admm.max_iterations);
  EXPECT_GT(r.admm_history.back().primal_residual, 1e-4);
  for (const AdmmIteration& h : r.admm_history) {
    // Absolute tolerance plus the relative one (0 by default).
    EXPECT_DOUBLE_EQ(h.primal_tolerance, p.config.admm.primal_tolerance);
    // The Jacobian is evaluated only where the primal test passes.
    EXPECT_EQ(h.jt_dual_residual<0, h.primal_residual> h.primal_tolerance);
    EXPECT_EQ(h.stationarity < 0, h.jt_dual_residual < 0);
    EXPECT_GE(h.dual_residual, 0.0);
  }

  // paper_case at the defaults: the primal test passes from iteration 16 on,
  // but the multipliers of the cruise's active velocity chain are far from
  // balanced (the relative dual residual stays near 1), so no stop.
  p = Load("examples/paper_case.json");
  p.method = Method::kTebVs;
  r = MakePlanner().Plan(p).value();
  EXPECT_EQ(r.status, PlanStatus::kIterationLimit);
  int evaluated = 0;
  for (const AdmmIteration& h : r.admm_history) {
    if (h.jt_dual_residual < 0) continue;
    ++evaluated;
    EXPECT_GT(h.jt_dual_residual, h.dual_tolerance);
    // dual_tolerance = 1e-4 + 1e-3 * scale: the scale is at least the
    // stationarity's terms, so the dual residual is within 10 of the scale.
    EXPECT_LT(h.jt_dual_residual, 10.0 * (h.dual_tolerance - 1e-4) / 1e-3);
  }
  EXPECT_GE(evaluated, 3);

  // A loose relative dual tolerance: the last round stops at the first
  // iteration that meets both, and only there.
  p.config.admm.dual_relative_tolerance = 10.0;
  r = MakePlanner().Plan(p).value();
  EXPECT_EQ(r.status, PlanStatus::kConverged);
  ASSERT_FALSE(r.admm_history.empty());
  const AdmmIteration& last = r.admm_history.back();
  EXPECT_LE(last.primal_residual, last.primal_tolerance);
  EXPECT_GE(last.jt_dual_residual, 0.0);
  EXPECT_LE(last.jt_dual_residual, last.dual_tolerance);
  EXPECT_LE(last.stationarity, last.dual_tolerance);
  EXPECT_LT(static_cast<int>(r.admm_history.size()),
            p.config.admm.max_iterations);
  for (size_t i = 0; i + 1 < r.admm_history.size(); ++i) {
    const AdmmIteration& h = r.admm_history[i];
    EXPECT_FALSE(h.primal_residual <= h.primal_tolerance &&
                 h.jt_dual_residual >= 0 &&
                 h.jt_dual_residual <= h.dual_tolerance &&
                 h.stationarity <= h.dual_tolerance)
        << i;
  }

  // Splitting from the first round, so that the budget runs out inside the
  // ADMM iteration (its first iteration always runs).
  p.config.admm.dual_relative_tolerance = 1e-3;
  p.config.admm.classic_start = false;
  p.config.optimization.max_solve_time = 1e-3;
  r = MakePlanner().Plan(p).value();
  EXPECT_EQ(r.status, PlanStatus::kTimeLimit);
  EXPECT_GE(r.admm_history.size(), 1u);
  EXPECT_LT(static_cast<int>(r.admm_history.size()),
            p.config.admm.max_iterations);
}

// Boyd's dual residual, its scale and the stationarity on two components
// whose Jacobian rows are known: g_0 touches unknowns 0 and 1, g_1 (an
// equality) unknown 1.
TEST(MeasureDual, HandComputedValues) {
  double v0 = 0.2, eta0 = 1.5, v1 = 0, zeta1 = -0.5;
  std::vector<SplitComponent> comps(2);
  comps[0].equality = false;
  comps[0].slack = &v0;
  comps[0].multiplier = &eta0;
  comps[1].equality = true;
  comps[1].slack = &v1;
  comps[1].multiplier = &zeta1;
  SplitJacobian jac;
  jac.objective_gradient = {0.1, -0.4};
  jac.row_start = {0, 2, 3};
  jac.entries = {{0, 2.0}, {1, -1.0}, {1, 3.0}};
  const double rho = 10;
  const DualResiduals d = MeasureDual(comps, jac, {0.01, 0.0}, rho);
  // rho J^T dv = 10 * (2 * 0.01, -1 * 0.01) = (0.2, -0.1).
  EXPECT_DOUBLE_EQ(d.dual, 0.2);
  // J^T eta = (3, -1.5), J^T zeta = (0, -1.5), grad F = (0.1, -0.4).
  EXPECT_DOUBLE_EQ(d.dual_scale, 3.0);
  // grad F + J^T eta + J^T zeta = (3.1, -3.4).
  EXPECT_DOUBLE_EQ(d.stationarity, 3.4);
}

// admm.cold_primal_stop: a cold plan's last round ends at the first
// iteration whose primal test passes with the objective (nearly) still. On
// examples/straight.json that is iteration 12 (20 without: the primal test
// passes from iteration 12 on, the dual test never), with every split family
// within 1e-4 and the band's duration within 1e-3 of the 20-iteration one. A
// warm plan is not cold: with the option it runs as without.
TEST(TebVs, ColdPrimalStopEndsAtThePrimalTest) {
  Result cold[2];
  std::vector<AdmmIteration> warm[2];
  for (int on : {0, 1}) {
    Problem p = Load("examples/straight.json");
    p.method = Method::kTebVs;
    p.config.admm.cold_primal_stop = on ? 1e-3 : 0.0;
    Planner planner = MakePlanner();
    cold[on] = planner.Plan(p).value();
    ExpectSplitFamiliesWithin(cold[on].violations, 1e-4);
    EXPECT_EQ(cold[on].status, PlanStatus::kIterationLimit);
    ASSERT_FALSE(cold[on].admm_history.empty());
    const AdmmIteration& last = cold[on].admm_history.back();
    EXPECT_LE(last.primal_residual, last.primal_tolerance);
    // The same warm plan from the same band (the cold plan without it).
    Planner again = MakePlanner();
    p.config.admm.cold_primal_stop = 0.0;
    (void)again.Plan(p).value();
    p.config.admm.cold_primal_stop = on ? 1e-3 : 0.0;
    warm[on] = again.Plan(p).value().admm_history;
  }
  EXPECT_EQ(cold[0].admm_history.size(), 20u);  // max_iterations
  EXPECT_EQ(cold[1].admm_history.size(), 12u);
  // Up to the stop both are the same iterations.
  for (size_t i = 0; i < cold[1].admm_history.size(); ++i) {
    EXPECT_EQ(cold[0].admm_history[i].primal_residual,
              cold[1].admm_history[i].primal_residual);
  }
  EXPECT_NEAR(cold[1].duration, cold[0].duration, 1e-3 * cold[0].duration);
  EXPECT_NE(cold[1].duration, cold[0].duration);
  ASSERT_EQ(warm[0].size(), warm[1].size());
  ASSERT_FALSE(warm[0].empty());
  for (size_t i = 0; i < warm[0].size(); ++i) {
    EXPECT_EQ(warm[0][i].primal_residual, warm[1][i].primal_residual);
    EXPECT_EQ(warm[0][i].objective, warm[1][i].objective);
  }
}

// A split problem on the band TEB-VS plans for `file`, with its obstacle
// terms when `with_obstacles`.
struct SplitProblemOf {
  explicit SplitProblemOf(const char* file, bool with_obstacles = false)
      : p(Load(file)) {
    p.method = Method::kTebVs;
    Planner planner = MakePlanner();
    planned = planner.Plan(p).ok();
    band = planner.band();
    ConfigureSplit(p, &split);
    if (with_obstacles) {
      scene = CollisionScene::Build(p).value();
      footprint = Footprint::From(p.config.robot.footprint);
      assoc = AssociateObstacles(*scene, footprint, band, p.config.obstacles);
      terms.scene = scene.get();
      terms.footprint = &footprint;
      terms.association = &assoc;
      terms.stamps = band.TimeStamps();
    }
    problem = std::make_unique<TebProblem>(
        &band, p, AttachViaPoints(band, p.via_points, true),
        DtLowerBound::kManifold, with_obstacles ? &terms : nullptr, &split);
  }
  Problem p;
  bool planned = false;
  Band band;
  SplitState split;
  std::shared_ptr<const CollisionScene> scene;
  Footprint footprint;
  std::vector<std::vector<int>> assoc;
  ObstacleTerms terms;
  std::unique_ptr<TebProblem> problem;
};

// The Jacobian rows EvaluateSplit returns are dg/dx: checked against central
// differences of g on a split problem of paper_case's band.
TEST(EvaluateSplit, JacobianMatchesNumericDifferences) {
  SplitProblemOf s("examples/paper_case.json");
  ASSERT_TRUE(s.planned);
  Band& band = s.band;
  TebProblem& problem = *s.problem;
  std::vector<double> g, gp, gm;
  double f = 0, fp = 0, fm = 0;
  SplitJacobian jac;
  problem.EvaluateSplit(&g, &f, &jac);
  ASSERT_FALSE(g.empty());
  ASSERT_EQ(jac.row_start.size(), g.size() + 1);
  const int n = static_cast<int>(jac.objective_gradient.size());
  ASSERT_EQ(n, 4 * band.num_intervals() - 3);
  // Unknown u: dt_k at 4k, pose i's coordinates at 4i - 3 .. 4i - 1.
  auto value = [&](int u) -> double& {
    if (u % 4 == 0) return band.dts()[u / 4];
    const int i = (u + 3) / 4;
    return band.poses()[i].data()[(u + 3) % 4];
  };
  for (int u = 1; u < n; u += 7) {  // a spread of unknowns of every kind
    const double x = value(u), h = 1e-6;
    value(u) = x + h;
    problem.EvaluateSplit(&gp, &fp);
    value(u) = x - h;
    problem.EvaluateSplit(&gm, &fm);
    value(u) = x;
    EXPECT_NEAR(jac.objective_gradient[u], (fp - fm) / (2 * h),
                1e-5 * (1 + std::abs(jac.objective_gradient[u])))
        << "dF/dx at unknown " << u;
    for (size_t k = 0; k < g.size(); ++k) {
      double analytic = 0;
      for (int e = jac.row_start[k]; e < jac.row_start[k + 1]; ++e) {
        if (jac.entries[e].first == u) analytic += jac.entries[e].second;
      }
      EXPECT_NEAR(analytic, (gp[k] - gm[k]) / (2 * h),
                  1e-5 * (1 + std::abs(analytic)))
          << "component " << k << " unknown " << u;
    }
  }
}

// The residuals an x-step leaves (BandedLevenbergMarquardt::residuals_at_x)
// give g and F exactly as evaluating the blocks again does, whether its last
// trial was accepted or not (a huge trust region makes the first trials
// fail): on obstacles.json with its obstacle terms (several split components
// per block) and on car_like_turn (the turning radius's split form); a reset
// solver has none.
TEST(EvaluateSplit, ResidualsOfTheXStepGiveTheSameG) {
  bool last_rejected = false;  // in some Solve (obstacles.json has them)
  for (const char* file :
       {"examples/obstacles.json", "examples/car_like_turn.json"}) {
    SCOPED_TRACE(file);
    SplitProblemOf s(file, /*with_obstacles=*/true);
    ASSERT_TRUE(s.planned);
    TebProblem& problem = *s.problem;
    ASSERT_TRUE(s.split.active);
    ASSERT_FALSE(problem.split_components().empty());
    int k = 0;
    for (const SplitComponent& c : problem.split_components()) {
      *c.slack = c.equality ? 0.0 : 0.01 * (k % 5);
      *c.multiplier = 0.3 * (k % 3);
      ++k;
    }
    BandedLevenbergMarquardt solver = problem.MakeBandedSolver();
    EXPECT_EQ(solver.residuals_at_x(), nullptr);
    // 1, 3 and 8 iterations; a huge trust region (the first trials fail);
    // and no tolerance with one trial per iteration, which runs until a step
    // is rejected after accepted ones.
    for (int run = 0; run < 5; ++run) {
      {
        const int iterations = run < 3 ? std::array<int, 3>{1, 3, 8}[run] : 100;
        BandedLmOptions o;
        o.max_iterations = iterations;
        if (run == 3) o.initial_trust_region_radius = 1e12;
        if (run == 4) {
          o.max_trials_per_iteration = 1;
          o.function_tolerance = 0;
          o.gradient_tolerance = 0;
          o.parameter_tolerance = 0;
        }
        const BandedLmSummary sum = solver.Solve(o);
        ASSERT_NE(sum.termination, BandedLmSummary::Termination::kFailure);
        if (sum.successful_steps == 0) {
          // No accepted step: nothing to read (the caller evaluates).
          EXPECT_EQ(solver.residuals_at_x(), nullptr);
          continue;
        }
        ASSERT_FALSE(sum.history.empty());
        last_rejected = last_rejected || !sum.history.back().step_is_successful;
        ASSERT_NE(solver.residuals_at_x(), nullptr);
        std::vector<double> g, g_from;
        double f = 0, f_from = -1;
        problem.EvaluateSplit(&g, &f);
        ASSERT_TRUE(problem.SplitFromResiduals(*solver.residuals_at_x(),
                                               &g_from, &f_from));
        ASSERT_EQ(g.size(), g_from.size());
        for (size_t i = 0; i < g.size(); ++i)
          EXPECT_EQ(g[i], g_from[i]) << "component " << i << ", " << iterations;
        EXPECT_EQ(f, f_from);
        EXPECT_GT(f, 0.0);
      }
    }
    // A residual vector of another layout is refused.
    std::vector<double> g;
    double f = 0;
    EXPECT_FALSE(
        problem.SplitFromResiduals(std::vector<double>(3, 0.0), &g, &f));
    problem.ResetBandedSolver(&solver);
    EXPECT_EQ(solver.residuals_at_x(), nullptr);
  }
  EXPECT_TRUE(last_rejected);
}

// EvaluateSplitKeeping (the dual test's Jacobian from the solver's
// linearization, kept for the next x-step) gives EvaluateSplit's g, F and
// Jacobian bit for bit, so does the folded Jacobian (the dual test's sums
// without the rows) MeasureDual's residuals, and the x-step that starts from
// the kept linearization takes the same step as one that linearizes itself: on
// obstacles.json with its obstacle terms and on car_like_turn, after x-steps
// of 1 and 3 iterations.
TEST(EvaluateSplit, KeptLinearizationGivesTheSameJacobianAndXStep) {
  for (const char* file :
       {"examples/obstacles.json", "examples/car_like_turn.json"}) {
    SCOPED_TRACE(file);
    SplitProblemOf s(file, /*with_obstacles=*/true);
    ASSERT_TRUE(s.planned);
    TebProblem& problem = *s.problem;
    ASSERT_FALSE(problem.split_components().empty());
    int k = 0;
    for (const SplitComponent& c : problem.split_components()) {
      *c.slack = c.equality ? 0.0 : 0.01 * (k % 5);
      *c.multiplier = 0.3 * (k % 3);
      ++k;
    }
    BandedLevenbergMarquardt kept = problem.MakeBandedSolver();
    BandedLevenbergMarquardt fresh = problem.MakeBandedSolver();
    EXPECT_FALSE(kept.has_kept_linearization());
    for (int iterations : {1, 3, 1}) {
      std::vector<double> g, g_kept;
      double f = 0, f_kept = -1;
      SplitJacobian jac, jac_kept;
      problem.EvaluateSplit(&g, &f, &jac);
      problem.EvaluateSplitKeeping(&kept, &g_kept, &f_kept, &jac_kept);
      ASSERT_TRUE(kept.has_kept_linearization());
      ASSERT_EQ(g.size(), g_kept.size());
      for (size_t i = 0; i < g.size(); ++i) EXPECT_EQ(g[i], g_kept[i]) << i;
      EXPECT_EQ(f, f_kept);
      EXPECT_GT(f, 0.0);
      EXPECT_EQ(jac.objective_gradient, jac_kept.objective_gradient);
      EXPECT_EQ(jac.row_start, jac_kept.row_start);
      EXPECT_EQ(jac.entries, jac_kept.entries);
      ASSERT_FALSE(jac.entries.empty());
      // Folded (the rows summed during the evaluation, SplitJacobian::fold),
      // plain and kept: MeasureDual's residuals bit for bit.
      std::vector<double> change(g.size());
      for (size_t i = 0; i < change.size(); ++i)
        change[i] = 1e-3 * static_cast<double>(i % 7) - 2e-3;
      const double rho = s.split.rho;
      const DualResiduals rows =
          MeasureDual(problem.split_components(), jac, change, rho);
      EXPECT_GT(rows.dual, 0.0);
      EXPECT_GT(rows.stationarity, 0.0);
      for (int keep : {0, 1}) {
        SplitJacobian folded;
        folded.fold = true;
        folded.fold_dv.resize(change.size());
        for (size_t i = 0; i < change.size(); ++i)
          folded.fold_dv[i] = rho * change[i];
        std::vector<double> g_fold;
        double f_fold = -1;
        BandedLevenbergMarquardt other = problem.MakeBandedSolver();
        if (keep) {
          problem.EvaluateSplitKeeping(&other, &g_fold, &f_fold, &folded);
        } else {
          problem.EvaluateSplit(&g_fold, &f_fold, &folded);
        }
        EXPECT_TRUE(folded.entries.empty());
        EXPECT_EQ(g_fold, g);
        EXPECT_EQ(folded.objective_gradient, jac.objective_gradient);
        const DualResiduals sums =
            MeasureDual(problem.split_components(), folded, change, rho);
        EXPECT_EQ(sums.dual, rows.dual) << keep;
        EXPECT_EQ(sums.dual_scale, rows.dual_scale) << keep;
        EXPECT_EQ(sums.stationarity, rows.stationarity) << keep;
      }
      // The same x-step from the kept linearization and from a solver that
      // linearizes, from the same band.
      const std::vector<Pose2> poses = s.band.poses();
      const std::vector<double> dts = s.band.dts();
      BandedLmOptions o;
      o.max_iterations = iterations;
      const BandedLmSummary a = kept.Solve(o);
      EXPECT_FALSE(kept.has_kept_linearization());  // used up
      const std::vector<Pose2> poses_kept = s.band.poses();
      const std::vector<double> dts_kept = s.band.dts();
      std::copy(poses.begin(), poses.end(), s.band.poses().begin());
      std::copy(dts.begin(), dts.end(), s.band.dts().begin());
      const BandedLmSummary b = fresh.Solve(o);
      EXPECT_GT(a.successful_steps, 0);
      EXPECT_EQ(a.initial_cost, b.initial_cost);
      EXPECT_EQ(a.final_cost, b.final_cost);
      EXPECT_EQ(a.iterations, b.iterations);
      EXPECT_EQ(a.final_trust_region_radius, b.final_trust_region_radius);
      EXPECT_EQ(dts_kept, s.band.dts());
      for (size_t i = 0; i < poses.size(); ++i) {
        EXPECT_EQ(poses_kept[i].x(), s.band.poses()[i].x()) << i;
        EXPECT_EQ(poses_kept[i].y(), s.band.poses()[i].y()) << i;
        EXPECT_EQ(poses_kept[i].theta(), s.band.poses()[i].theta()) << i;
      }
    }
    // Dropped, and gone after a reset.
    std::vector<double> g;
    double f = 0;
    SplitJacobian jac;
    problem.EvaluateSplitKeeping(&kept, &g, &f, &jac);
    ASSERT_TRUE(kept.has_kept_linearization());
    kept.DropLinearization();
    EXPECT_FALSE(kept.has_kept_linearization());
    problem.EvaluateSplitKeeping(&kept, &g, &f, &jac);
    problem.ResetBandedSolver(&kept);
    EXPECT_FALSE(kept.has_kept_linearization());
  }
}

// The best iterate: least excess beyond the tolerance, then least objective;
// restored with its split state unless it is the last one.
TEST(BestIterate, KeepsLeastExcessThenLeastCost) {
  Band band;
  band.poses() = {Pose2(0, 0, 0), Pose2(1, 0, 0)};
  band.dts() = {1.0};
  double v = 0, eta = 0;
  std::vector<SplitComponent> comps(1);
  comps[0].slack = &v;
  comps[0].multiplier = &eta;
  BestIterate best;
  best.tolerance = 1e-4;
  auto offer = [&](double excess, double objective, int it, double x) {
    band.poses()[1] = Pose2(x, 0, 0);
    v = x;
    eta = 2 * x;
    best.Offer(excess, objective, it, band, comps);
  };
  offer(0.5, 1.0, 1, 1.0);
  offer(0.1, 3.0, 2, 2.0);   // less excess: best
  offer(0.2, 0.5, 3, 3.0);   // more excess, cheaper: not
  offer(5e-5, 9.0, 4, 4.0);  // within tolerance: best
  offer(8e-5, 8.0, 5, 5.0);  // within tolerance too, cheaper: best
  offer(0.3, 0.1, 6, 6.0);
  EXPECT_EQ(best.iteration(), 5);
  ASSERT_TRUE(best.Restore(6, &band, comps));
  EXPECT_DOUBLE_EQ(band.poses()[1].x(), 5.0);
  EXPECT_DOUBLE_EQ(v, 5.0);
  EXPECT_DOUBLE_EQ(eta, 10.0);
  EXPECT_FALSE(best.Restore(5, &band, comps));  // it is the last one
}

// Under a time budget of a few ADMM iterations the plan returns the best
// iterate of the round, never one worse than its first iteration.
TEST(TebVs, TimeBudgetReturnsTheBestIterate) {
  Problem p = Load("examples/paper_case.json");
  p.method = Method::kTebVs;
  p.config.admm.classic_start = false;
  p.config.optimization.no_outer_iterations = 1;  // one round: every iterate
  int limited = 0;
  for (double budget : {1e-3, 2e-3, 3e-3, 5e-3, 8e-3}) {
    p.config.optimization.max_solve_time = budget;
    const Result r = MakePlanner().Plan(p).value();
    if (r.status != PlanStatus::kTimeLimit || r.admm_history.empty()) continue;
    ++limited;
    double first = r.admm_history.front().primal_residual;  // >= its excess
    double least = first;
    for (const AdmmIteration& h : r.admm_history)
      least = std::min(least, h.primal_residual);
    const double excess =
        std::max({r.violations.velocity, r.violations.angular_velocity,
                  r.violations.acceleration, r.violations.angular_acceleration,
                  r.violations.kinematics});
    EXPECT_LE(excess, first + 1e-12) << budget;
    EXPECT_LE(excess, std::max(least, p.config.admm.primal_tolerance) + 1e-12)
        << budget;
  }
  EXPECT_GE(limited, 1);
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
