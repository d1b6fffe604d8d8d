// Band selection: hysteresis holds a class under small cost noise and
// switches when one side closes; blocking period; detour pruning; cost.
#include "homotopy/selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace tebvs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Two classes of nearly equal cost, 10 * (1 + noise), noise within +-4 %;
// the previous choice is `last` and the result becomes the next `last`.
int Switches(double hysteresis, int cycles) {
  HomotopyOptions o;
  o.selection_cost_hysteresis = hysteresis;
  o.selection_prefer_initial_plan = 1.0;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> noise(-0.04, 0.04);
  SwitchState state;
  int last = 0, switches = 0;
  for (int c = 0; c < cycles; ++c) {
    std::vector<SelectionEntry> e(2);
    for (int i = 0; i < 2; ++i) {
      e[i].cost = 10.0 * (1.0 + noise(rng));
      e[i].last_best = i == last;
    }
    const int chosen = SelectBand(e, o, 0.1 * c, &state);
    if (chosen != last) ++switches;
    last = chosen;
  }
  return switches;
}

TEST(SelectBand, HysteresisHoldsAClassUnderSmallCostNoise) {
  EXPECT_EQ(Switches(0.9, 200), 0);
  EXPECT_GT(Switches(1.0, 200), 20);  // without hysteresis it flips
}

TEST(SelectBand, SwitchesWhenOneSideCloses) {
  HomotopyOptions o;
  o.selection_cost_hysteresis = 0.9;
  SwitchState state;
  std::vector<SelectionEntry> e(2);
  e[0] = {10.0, true, true, false};
  e[1] = {10.5, true, false, false};
  EXPECT_EQ(SelectBand(e, o, 0.0, &state), 0);
  e[0].cost = 14.0;  // the chosen side narrows: its cost rises
  EXPECT_EQ(SelectBand(e, o, 0.1, &state), 1);
  e[0].last_best = false;
  e[1].last_best = true;
  e[0].cost = kInf;  // closed: infeasible
  EXPECT_EQ(SelectBand(e, o, 0.2, &state), 1);
  e[1].cost = kInf;  // both closed: none
  EXPECT_EQ(SelectBand(e, o, 0.3, &state), -1);
}

TEST(SelectBand, BlockingPeriodHoldsASwitch) {
  HomotopyOptions o;
  o.switching_blocking_period = 1.0;
  SwitchState state;
  std::vector<SelectionEntry> e(2);
  e[0] = {10.0, true, true, false};
  e[1] = {5.0, true, false, false};
  EXPECT_EQ(SelectBand(e, o, 0.0, &state), 1);  // first switch allowed
  e[0].last_best = false;
  e[1].last_best = true;
  e[0].cost = 1.0;
  EXPECT_EQ(SelectBand(e, o, 0.5, &state), 1);  // blocked
  EXPECT_EQ(SelectBand(e, o, 1.2, &state), 0);  // period over
}

TEST(SelectBand, PrefersTheInitialPlansClassAndSkipsUnselectable) {
  HomotopyOptions o;  // prefer 0.95
  SwitchState state;
  std::vector<SelectionEntry> e(3);
  e[0] = {10.0, true, false, true};
  e[1] = {9.6, true, false, false};
  e[2] = {1.0, false, false, false};            // pruned
  EXPECT_EQ(SelectBand(e, o, 0.0, &state), 0);  // 9.5 < 9.6
  e[1].cost = 9.4;
  EXPECT_EQ(SelectBand(e, o, 0.0, &state), 1);
}

TEST(SelectionCost, ScalesObstacleAndViaPointFamilies) {
  HomotopyOptions o;
  o.selection_obst_cost_scale = 100;
  o.selection_viapoint_cost_scale = 2;
  Result r;
  r.status = PlanStatus::kIterationLimit;
  r.feasible = true;
  r.duration = 7.0;
  r.stats.cost = {{"time_optimal", 3.0},
                  {"obstacle", 0.5},
                  {"dynamic_obstacle", 0.25},
                  {"via_points", 1.0},
                  {"velocity", 0.1}};
  EXPECT_DOUBLE_EQ(SelectionCost(r, o), 3.0 + 50 + 25 + 2 + 0.1);
  o.selection_alternative_time_cost = true;
  EXPECT_DOUBLE_EQ(SelectionCost(r, o), 7.0 + 50 + 25 + 2 + 0.1);
  r.stats.cost.clear();
  EXPECT_EQ(SelectionCost(r, o), 0.0);
  r.feasible = false;
  EXPECT_EQ(SelectionCost(r, o), kInf);
  r.feasible = true;
  r.status = PlanStatus::kFailed;
  EXPECT_EQ(SelectionCost(r, o), kInf);
}

std::vector<TrajectoryPoint> Line(double heading, double length, double dt) {
  std::vector<TrajectoryPoint> t;
  for (int i = 0; i <= 10; ++i) {
    TrajectoryPoint p;
    p.x = std::cos(heading) * length * i / 10;
    p.y = std::sin(heading) * length * i / 10;
    p.t = dt * i;
    t.push_back(p);
  }
  return t;
}

TEST(DetourReason, BackwardsAndTooLong) {
  HomotopyOptions o;  // tolerance pi / 2, ratio 3, vector 0.4
  const auto best = Line(0.0, 2.0, 0.5);
  EXPECT_EQ(DetourReason(Line(1.0, 2.0, 0.5), 5, best, 5, o), "");
  EXPECT_EQ(DetourReason(Line(2.0, 2.0, 0.5), 5, best, 5, o),
            "detour backwards");
  EXPECT_EQ(DetourReason(Line(0.2, 2.0, 0.5), 16, best, 5, o), "too long");
  EXPECT_EQ(DetourReason(Line(0.2, 2.0, 0.5), 14, best, 5, o), "");
  // A band too short to have a heading is not judged by it.
  EXPECT_EQ(DetourReason(Line(3.0, 0.3, 0.5), 1, best, 5, o), "");
  double h = 0;
  EXPECT_FALSE(StartHeading(Line(0, 0.3, 1), 0.4, &h));
  EXPECT_TRUE(StartHeading(Line(0.5, 1.0, 1), 0.4, &h));
  EXPECT_NEAR(h, 0.5, 1e-12);
}

}  // namespace
}  // namespace tebvs
