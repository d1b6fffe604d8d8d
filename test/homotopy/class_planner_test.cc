// The class planner on small scenes: one band per class, the chosen one
// marked and the cheapest feasible; held under repeated plans; switches when
// its side closes; keeps to max_solve_time; same as one Planner when off.
#include "homotopy/class_planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "admm/admm.h"
#include "core/result_json.h"
#include "homotopy/signature.h"

namespace tebvs {
namespace {

Problem Ahead(double obstacle_y = 0.15) {
  Problem p;
  p.start.pose = Pose2(0, 0, 0);
  p.goal.pose = Pose2(5, 0, 0);
  p.config.robot.max_vel_x = 0.5;
  p.config.robot.max_vel_theta = 1.0;
  p.config.robot.acc_lim_theta = 1.0;
  Obstacle o;
  o.type = Obstacle::Type::kCircle;
  o.position = {2.5, obstacle_y};
  o.radius = 0.2;
  p.obstacles = {o};
  p.config.homotopy.enable_homotopy_class_planning = true;
  p.config.homotopy.simple_exploration = true;
  return p;
}

int Chosen(const Result& r) {
  int chosen = -1;
  for (size_t i = 0; i < r.candidates.size(); ++i)
    if (r.candidates[i].chosen) {
      EXPECT_EQ(chosen, -1) << "one chosen band";
      chosen = static_cast<int>(i);
    }
  return chosen;
}

// Mean y of a band's poses: > 0 passes left of the obstacle.
double Side(const CandidateBand& c) {
  double y = 0;
  for (const TrajectoryPoint& p : c.trajectory) y += p.y;
  return y / static_cast<double>(c.trajectory.size());
}

TEST(ClassPlanner, OneBandPerSideTheCheapestChosen) {
  ClassPlanner planner;
  StatusOr<Result> r = planner.Plan(Ahead());
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_GE(r->candidates.size(), 2u);
  const int chosen = Chosen(*r);
  ASSERT_GE(chosen, 0);
  const CandidateBand& c = r->candidates[chosen];
  EXPECT_TRUE(c.feasible);
  EXPECT_FALSE(c.space_time);
  EXPECT_EQ(c.signature.size(), 2u);
  // The result is the chosen band's.
  ASSERT_EQ(r->trajectory.size(), c.trajectory.size());
  EXPECT_EQ(r->trajectory.back().t, c.trajectory.back().t);
  bool left = false, right = false;
  for (const CandidateBand& b : r->candidates) {
    if (!b.planned || !b.dropped.empty()) continue;
    if (b.feasible) {
      left = left || Side(b) > 0.05;
      right = right || Side(b) < -0.05;
    }
    // The chosen is the least cost of the selectable ones (hysteresis and
    // initial-plan preference: factors 1 and 0.95).
    const double factor = b.initial_plan_class ? 0.95 : 1.0;
    const double cf = c.initial_plan_class ? 0.95 : 1.0;
    EXPECT_LE(c.cost * cf, b.cost * factor + 1e-9);
  }
  EXPECT_TRUE(left);
  EXPECT_TRUE(right);
  // Below the obstacle (0.15 above the line) is shorter but nearer it:
  // selection_obst_cost_scale 100 makes the wider pass above cheaper.
  EXPECT_GE(planner.num_bands(), 2);
}

// selection_dropping_probability 1 drops every band it may: the last chosen
// stays, and on the first plan (none chosen yet) the first band, so a plan
// is always returned (it indexed an empty list before).
TEST(ClassPlanner, DroppingEveryBandKeepsOne) {
  Problem p = Ahead();
  p.config.homotopy.selection_dropping_probability = 1.0;
  ClassPlanner planner;
  for (int k = 0; k < 3; ++k) {
    StatusOr<Result> r = planner.Plan(p);
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_FALSE(r->trajectory.empty());
    EXPECT_EQ(Chosen(*r), 0);
  }
}

// max_number_plans_in_current_class: with 1 (the default) every candidate
// that is not dropped is in a class of its own; with 2 the class of the band
// driven gets a second band (the initial plan's or an explored path's), both
// planned and selectable, and kept for the next plan; the other classes
// still one band each.
TEST(ClassPlanner, PlansInCurrentClass) {
  auto count_in_chosen_class = [](const Result& r) {
    const int chosen = Chosen(r);
    int n = 0;
    for (const CandidateBand& c : r.candidates) {
      if (!c.planned || !c.dropped.empty()) continue;
      HomotopySignature a, b;
      a.h = {c.signature[0], c.signature[1]};
      b.h = {r.candidates[chosen].signature[0],
             r.candidates[chosen].signature[1]};
      n += SameClass(a, b, 0.1) ? 1 : 0;
    }
    return n;
  };
  auto distinct = [](const Result& r) {
    std::vector<HomotopySignature> seen;
    for (const CandidateBand& c : r.candidates) {
      if (!c.planned || !c.dropped.empty()) continue;
      HomotopySignature s;
      s.h = {c.signature[0], c.signature[1]};
      for (const HomotopySignature& t : seen)
        if (SameClass(s, t, 0.1)) return false;
      seen.push_back(s);
    }
    return true;
  };
  Problem p = Ahead();
  p.config.homotopy.simple_exploration = false;  // the roadmap: many paths
  p.config.homotopy.max_number_classes = 4;
  ClassPlanner one;
  for (int k = 0; k < 3; ++k) {
    StatusOr<Result> r = one.Plan(p);
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_TRUE(distinct(*r)) << k;
    EXPECT_EQ(count_in_chosen_class(*r), 1) << k;
  }
  p.config.homotopy.max_number_plans_in_current_class = 2;
  ClassPlanner two;
  ASSERT_TRUE(two.Plan(p).ok());  // no class chosen yet: one band each
  for (int k = 0; k < 3; ++k) {
    StatusOr<Result> r = two.Plan(p);
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(count_in_chosen_class(*r), 2) << k;
  }
  EXPECT_GE(two.num_bands(), 2);
}

TEST(ClassPlanner, DisabledIsOnePlanner) {
  Problem p = Ahead();
  p.config.homotopy.enable_homotopy_class_planning = false;
  ClassPlanner classes;
  Planner single = MakePlanner();
  StatusOr<Result> a = classes.Plan(p);
  StatusOr<Result> b = single.Plan(p);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_TRUE(a->candidates.empty());
  ASSERT_EQ(a->trajectory.size(), b->trajectory.size());
  for (size_t i = 0; i < a->trajectory.size(); ++i) {
    EXPECT_EQ(a->trajectory[i].x, b->trajectory[i].x);
    EXPECT_EQ(a->trajectory[i].y, b->trajectory[i].y);
  }
}

TEST(ClassPlanner, HoldsItsClassAndSwitchesWhenTheSideCloses) {
  Problem p = Ahead(0.0);  // symmetric: costs nearly equal
  p.config.homotopy.selection_cost_hysteresis = 0.9;
  ClassPlanner planner;
  double side = 0;
  for (int cycle = 0; cycle < 6; ++cycle) {
    StatusOr<Result> r = planner.Plan(p, 0.1 * cycle);
    ASSERT_TRUE(r.ok());
    const int chosen = Chosen(*r);
    ASSERT_GE(chosen, 0);
    const double s = Side(r->candidates[chosen]);
    if (cycle == 0) side = s;
    EXPECT_GT(s * side, 0) << "cycle " << cycle << ": switched sides";
  }
  // A wall closes the chosen side: from the obstacle out to 3 m.
  Obstacle wall;
  wall.type = Obstacle::Type::kSegment;
  const double sign = side > 0 ? 1.0 : -1.0;
  wall.start = {2.5, sign * 0.2};
  wall.end = {2.5, sign * 3.0};
  p.obstacles.push_back(wall);
  double after = side;
  for (int cycle = 0; cycle < 3; ++cycle) {
    StatusOr<Result> r = planner.Plan(p, 1.0 + 0.1 * cycle);
    ASSERT_TRUE(r.ok());
    const int chosen = Chosen(*r);
    ASSERT_GE(chosen, 0);
    after = Side(r->candidates[chosen]);
    EXPECT_TRUE(r->candidates[chosen].feasible);
  }
  EXPECT_LT(after * side, 0) << "still on the closed side";
}

TEST(ClassPlanner, MovingObstaclesGiveSpaceTimeClasses) {
  Problem p = Ahead();
  p.obstacles[0].dynamic = true;
  p.obstacles[0].velocity = {0.0, 0.05};
  ClassPlanner planner;
  StatusOr<Result> r = planner.Plan(p);
  ASSERT_TRUE(r.ok());
  ASSERT_FALSE(r->candidates.empty());
  for (const CandidateBand& c : r->candidates)
    if (c.planned) {
      EXPECT_TRUE(c.space_time);
      EXPECT_EQ(c.signature.size(), 1u);
    }
}

TEST(ClassPlanner, ThreadsDoNotChangeTheResult) {
  Problem p = Ahead();
  p.config.homotopy.roadmap_graph_seed = 3;
  p.config.homotopy.simple_exploration = false;
  ClassPlanner a, b;
  p.config.homotopy.enable_multithreading = true;
  StatusOr<Result> ra = a.Plan(p);
  p.config.homotopy.enable_multithreading = false;
  StatusOr<Result> rb = b.Plan(p);
  ASSERT_TRUE(ra.ok() && rb.ok());
  ASSERT_EQ(ra->candidates.size(), rb->candidates.size());
  for (size_t i = 0; i < ra->candidates.size(); ++i) {
    EXPECT_EQ(ra->candidates[i].chosen, rb->candidates[i].chosen);
    EXPECT_EQ(ra->candidates[i].trajectory.size(),
              rb->candidates[i].trajectory.size());
    EXPECT_EQ(ra->candidates[i].cost, rb->candidates[i].cost);
  }
}

TEST(ClassPlanner, UnderATinyBudgetStillReturnsAPlan) {
  Problem p = Ahead();
  p.config.optimization.max_solve_time = 1e-6;
  p.config.homotopy.enable_multithreading = false;
  ClassPlanner planner;
  StatusOr<Result> r = planner.Plan(p);
  ASSERT_TRUE(r.ok());
  ASSERT_FALSE(r->candidates.empty());
  EXPECT_TRUE(r->candidates[0].planned);
  EXPECT_FALSE(r->trajectory.empty());
  int skipped = 0;
  for (const CandidateBand& c : r->candidates)
    if (!c.planned) {
      ++skipped;
      EXPECT_EQ(c.dropped, "max_solve_time");
      EXPECT_FALSE(c.chosen);
    }
  EXPECT_GE(skipped, 1);  // the later bands found no time left
}

TEST(ClassPlanner, ResultJsonListsTheCandidates) {
  ClassPlanner planner;
  StatusOr<Result> r = planner.Plan(Ahead());
  ASSERT_TRUE(r.ok());
  const std::string json = ResultToJson(*r);
  EXPECT_NE(json.find("\"candidates\""), std::string::npos);
  EXPECT_NE(json.find("\"signature_type\": \"complex\""), std::string::npos);
  EXPECT_NE(json.find("\"chosen\": true"), std::string::npos);
  Problem off = Ahead();
  off.config.homotopy.enable_homotopy_class_planning = false;
  ClassPlanner single;
  StatusOr<Result> s = single.Plan(off);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(ResultToJson(*s).find("\"candidates\""), std::string::npos);
}

TEST(ClassPlanner, PlansAgainAfterInfeasibleBands) {
  Problem p = Ahead();
  Obstacle at_start;
  at_start.type = Obstacle::Type::kCircle;
  at_start.position = {0.1, 0.0};
  at_start.radius = 0.4;
  p.obstacles.push_back(at_start);  // the start is inside it
  ClassPlanner planner;
  for (int cycle = 0; cycle < 3; ++cycle) {
    StatusOr<Result> r = planner.Plan(p, cycle);
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_FALSE(r->feasible);
    EXPECT_FALSE(r->command.safe);
    EXPECT_EQ(Chosen(*r) >= 0, true);
  }
}

TEST(ClassPlanner, InvalidInputIsAnError) {
  Problem p = Ahead();
  p.config.trajectory.dt_ref = -1;
  ClassPlanner planner;
  EXPECT_FALSE(planner.Plan(p).ok());
}

}  // namespace
}  // namespace tebvs
