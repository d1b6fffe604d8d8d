#include "sim/report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "sim/scenario_json.h"
#include "sim/svg.h"
#include "teb/recovery.h"
#include "test/svg_elements.h"

namespace tebvs {
namespace {

// A run with given outcome, time and omega commands (v 0.3 throughout).
RunResult MakeRun(const std::string& planner, int64_t seed, Outcome outcome,
                  double time, std::vector<double> omegas) {
  RunResult r;
  r.planner = planner;
  r.seed = seed;
  r.metrics.outcome = outcome;
  r.metrics.reached = outcome == Outcome::kReached;
  r.metrics.time = time;
  r.metrics.end_position_error = seed * 0.1;
  r.metrics.min_clearance = 1.0 / seed;
  for (size_t i = 0; i < omegas.size(); ++i) {
    TraceSample s;
    s.t = 0.1 * i;
    s.pose = Pose2(0.1 * i, 0, 0);
    s.command = {0.3, 0.0, omegas[i], 0.0};
    s.phase = PhaseOf(s.command, 0.5);
    s.planning_ms = 1.0 + i;
    r.trace.push_back(s);
  }
  return r;
}

std::vector<RunResult> Fixture() {
  return {MakeRun("teb", 1, Outcome::kReached, 10.0, {0.0, 0.1, 0.3}),
          MakeRun("teb", 2, Outcome::kTimeout, 60.0, {0.0, 0.2}),
          MakeRun("dwa", 1, Outcome::kCollision, 5.0, {1.0, 0.0})};
}

TEST(SummarizeTest, RatesMeansAndPooledVariation) {
  const std::vector<RunResult> runs = Fixture();
  const PlannerSummary s = Summarize(runs, "teb");
  EXPECT_EQ(s.runs, 2);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.5);
  EXPECT_DOUBLE_EQ(s.timeout_rate, 0.5);
  EXPECT_DOUBLE_EQ(s.collision_rate, 0.0);
  ASSERT_TRUE(s.mean_time_to_goal.has_value());
  EXPECT_DOUBLE_EQ(*s.mean_time_to_goal, 10.0);  // reached runs only
  EXPECT_NEAR(s.mean_end_position_error, 0.15, 1e-12);
  EXPECT_DOUBLE_EQ(*s.min_clearance, 0.5);
  // Planning times pooled: 1, 2, 3, 1, 2.
  EXPECT_DOUBLE_EQ(s.plan_ms.mean, 1.8);
  EXPECT_DOUBLE_EQ(s.plan_ms.p50, 2.0);
  EXPECT_DOUBLE_EQ(s.plan_ms.max, 3.0);
  // |domega| in the linear phase (v 0.3, omega <= 0.3 is linear at 0.5 m):
  // 0.1, 0.2 and 0.2, pooled over both runs.
  const VariationStats& w = s.variation[kDomegaLinear];
  EXPECT_EQ(w.count, 3);
  EXPECT_NEAR(w.mean, 0.5 / 3, 1e-12);
  const double var =
      (std::pow(0.1 - 0.5 / 3, 2) + 2 * std::pow(0.2 - 0.5 / 3, 2)) / 3;
  EXPECT_NEAR(w.variance, var, 1e-12);
  EXPECT_NEAR(w.stddev, std::sqrt(var), 1e-12);
  const PlannerSummary d = Summarize(runs, "dwa");
  EXPECT_DOUBLE_EQ(d.collision_rate, 1.0);
  EXPECT_FALSE(d.mean_time_to_goal.has_value());
  // DWA's pair (1.0 -> 0.0) ends in a linear command: one linear pair.
  EXPECT_EQ(d.variation[kDomegaLinear].count, 1);
  EXPECT_DOUBLE_EQ(d.variation[kDomegaLinear].mean, 1.0);
}

TEST(ReportTest, JsonHoldsSummariesAndRuns) {
  Scenario sc;
  sc.name = "fixture";
  sc.difficulty["tortuosity"] = 1.5;
  const std::vector<RunResult> runs = Fixture();
  const nlohmann::json j =
      nlohmann::json::parse(ReportJson(sc, {"teb", "dwa"}, runs));
  EXPECT_EQ(j["scenario"], "fixture");
  EXPECT_EQ(j["difficulty"]["tortuosity"], 1.5);
  EXPECT_EQ(j["seeds"], nlohmann::json::array({1, 2}));
  const auto& teb = j["planners"]["teb"];
  EXPECT_EQ(teb["summary"]["runs"], 2);
  EXPECT_EQ(teb["summary"]["success_rate"], 0.5);
  EXPECT_EQ(teb["summary"]["mean_time_to_goal"], 10.0);
  EXPECT_EQ(teb["runs"].size(), 2u);
  EXPECT_EQ(teb["runs"][1]["outcome"], "timeout");
  EXPECT_TRUE(teb["runs"][1]["time_to_goal"].is_null());
  EXPECT_EQ(teb["summary"]["variation"]["domega_linear"]["count"], 3);
  EXPECT_TRUE(j["planners"]["dwa"]["summary"]["mean_time_to_goal"].is_null());
}

TEST(ReportTest, MarkdownHasTheTables) {
  Scenario sc;
  sc.name = "fixture";
  const std::string md = ReportMarkdown(sc, {"teb", "dwa"}, Fixture());
  EXPECT_NE(md.find("# fixture"), std::string::npos);
  EXPECT_NE(md.find("| teb | 0.50 | 0.00 | 0.50 | 10 |"), std::string::npos);
  EXPECT_NE(md.find("| dwa | 0.00 | 1.00 | 0.00 | - |"), std::string::npos);
  EXPECT_NE(md.find("| angular velocity, linear motion | teb | 3 | 0.16667 |"),
            std::string::npos);
}

TEST(ReportTest, CsvTraceOneRowPerSample) {
  RunResult r = MakeRun("teb", 1, Outcome::kReached, 1.0, {0.0, 0.5});
  r.trace.back().has_command = false;
  r.trace.front().plan_clearance_excess = 0.0125;
  r.trace.front().recovery = kRecoveryClearGoal | kRecoveryFreshBand;
  r.trace.back().plan_clearance_excess = 0.5;  // no command: not written
  const std::string csv = TraceCsv(r);
  std::istringstream in(csv);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0],
            "t,x,y,theta,v,vy,omega,v_cmd,vy_cmd,omega_cmd,planning_ms,phase,"
            "clearance,plan_ok,plan_status,plan_poses,plan_iterations,"
            "plan_clearance_excess,obstacles_seen,localization_error,latency,"
            "perception_ms,recovery");
  EXPECT_EQ(lines[1].rfind("0.000,0.000000,0.000000,0.000000,", 0), 0u);
  EXPECT_NE(
      lines[1].find(",linear,0.000000,1,converged,0,0,0.0125,0,0.000000,"
                    "0.000000,0.0000,clear_goal+fresh_band"),
      std::string::npos);
  EXPECT_EQ(lines[2].back(), ',');  // the final state has no plan
  EXPECT_NE(lines[2].find(",end,"), std::string::npos);
}

TEST(SvgTest, EqualAspectKeepsMetresSquare) {
  SvgPlot::Options o;
  o.width = 400;
  o.height = 300;
  o.equal_aspect = true;
  o.x_label = "x [m]";
  SvgPlot plot(o, 0, 10, 0, 1);  // wide data in a plot area of 180 x 216 px
  plot.Polyline({{0, 0}, {1, 0}}, "red");
  plot.Polyline({{0, 0}, {0, 1}}, "blue");
  const std::string svg = SvgPlot::Document({&plot});
  // Extract the two polylines' points.
  auto points = [&](const std::string& color) {
    const size_t at = svg.find("stroke=\"" + color + "\"");
    const size_t p = svg.find("points=\"", at) + 8;
    double x0, y0, x1, y1;
    std::sscanf(svg.c_str() + p, "%lf,%lf %lf,%lf", &x0, &y0, &x1, &y1);
    return std::hypot(x1 - x0, y1 - y0);
  };
  EXPECT_NEAR(points("red"), points("blue"), 0.02);
  EXPECT_NE(svg.find("x [m]"), std::string::npos);
}

TEST(SvgTest, PathsAndSolutionPlotsHaveAxesAndLegends) {
  const Scenario sc = LoadScenarioFile(std::string(TEBVS_SOURCE_DIR) +
                                       "/examples/paper_experiment.json")
                          .value();
  const std::vector<RunResult> runs = Fixture();
  const std::string paths = PathsSvg(sc, {"teb", "dwa"}, runs);
  for (const char* s : {"<svg", "x [m]", "y [m]", ">teb<", ">dwa<",
                        ">global path<", "<circle", "<polygon"}) {
    EXPECT_NE(paths.find(s), std::string::npos) << s;
  }
  const std::string vel = VelocitySvg({"teb", "dwa"}, runs);
  for (const char* s : {"t [s]", "v [m/s]", "omega [rad/s]", ">teb<"}) {
    EXPECT_NE(vel.find(s), std::string::npos) << s;
  }
  Result result;
  result.trajectory = {{0, 0, 0, 0, 0.2, 0, 0.1}, {1, 0.2, 0, 0.1, 0, 0, 0}};
  const std::string sol = SolutionSvg(sc.problem, result);
  for (const char* s : {"x [m]", ">trajectory (poses)<", ">footprint<",
                        "v [m/s]", "Solution (teb, failed)"}) {
    EXPECT_NE(sol.find(s), std::string::npos) << s;
  }
  EXPECT_EQ(XmlEscape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
}

using tebvs_test::SvgLegendEntries;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos;
       at = text.find(what, at + 1))
    ++n;
  return n;
}

// A problem with every kind of thing a plot draws: a static obstacle, a
// moving one, a map with occupied and unknown cells.
Problem EveryKindProblem() {
  Problem p;
  p.start.pose = Pose2(0, 0, 0);
  p.goal.pose = Pose2(4, 0, 0);
  Obstacle still;
  still.type = Obstacle::Type::kCircle;
  still.position = {2, 1};
  still.radius = 0.3;
  Obstacle moving = still;
  moving.position = {2, -2};
  moving.dynamic = true;
  moving.velocity = {0, 0.5};
  p.obstacles = {still, moving};
  MapSpec map;
  map.resolution = 0.5;
  map.origin = {-1, -3};
  map.width = 4;
  map.height = 2;
  // Row 0: unknown, unknown, free, occupied; row 1: free, unknown x 3.
  map.data = {-1, -1, 0, 100, 0, -1, -1, -1};
  p.map = map;
  p.config.robot.max_vel_x = 0.5;
  return p;
}

// solve --svg: a legend entry for every kind drawn, unknown cells, the moving
// obstacle along its path with time marks, limit lines on the velocity and
// acceleration panels.
TEST(SvgTest, SolutionPlotShowsLimitsAndEveryKindInTheLegend) {
  const Problem p = EveryKindProblem();
  Result result;
  // 0.83 m/s against a 0.5 limit, over 4 s.
  result.trajectory = {{0, 0, 0, 0, 0.83, 0, 0.1},
                       {2, 1.66, 0, 0.1, 0.4, 0, 0},
                       {4, 4, 0, 0, 0, 0, 0}};
  const std::string svg = SolutionSvg(p, result);
  const std::vector<std::string> legend = SvgLegendEntries(svg);
  for (const char* entry :
       {"unknown map cells", "obstacles (at t = 0)", "occupied map cells",
        "moving obstacle, 0.5 s", "trajectory (poses)", "footprint", "goal",
        "v [m/s]", "v limits", "omega [rad/s]", "omega limits", "a [m/s^2]",
        "a limits", "alpha [rad/s^2]", "alpha limits"}) {
    EXPECT_EQ(std::count(legend.begin(), legend.end(), entry), 1) << entry;
  }
  // Unknown cells in two row runs; the obstacle outlined every 0.5 s to 4 s.
  EXPECT_EQ(Count(svg, "fill=\"#ddd5ea\""), 2 + 1);  // + the legend box
  for (const char* mark : {">t = 1 s<", ">t = 2 s<", ">t = 3 s<", ">t = 4 s<"})
    EXPECT_EQ(Count(svg, mark), 1) << mark;
  EXPECT_EQ(Count(svg, "class=\"moving-path\""), 1);
  // Two lines per limit pair: v, omega, a and alpha.
  EXPECT_EQ(Count(svg, "class=\"limit\""), 8);

  // No map, no obstacles: no entries for them.
  Problem bare = p;
  bare.obstacles.clear();
  bare.map.reset();
  const std::vector<std::string> few =
      SvgLegendEntries(SolutionSvg(bare, result));
  for (const char* entry :
       {"unknown map cells", "obstacles (at t = 0)", "occupied map cells"})
    EXPECT_EQ(std::count(few.begin(), few.end(), entry), 0) << entry;
}

// simulate's velocities.svg: the robot's limits on both panels; paths.svg:
// the moving obstacle, time marks and the clearance panel.
TEST(SvgTest, SimulatePlotsShowLimitsMovingObstaclesAndClearance) {
  RobotOptions robot;
  robot.max_vel_x = 0.5;
  robot.max_vel_x_backwards = 0.2;
  robot.max_vel_theta = 0.3;
  const std::string vel = VelocitySvg({"teb", "dwa"}, Fixture(), robot);
  const std::vector<std::string> legend = SvgLegendEntries(vel);
  EXPECT_EQ(legend, (std::vector<std::string>{"teb", "dwa", "v limits", "teb",
                                              "dwa", "omega limits"}));
  EXPECT_EQ(Count(vel, "class=\"limit\""), 4);
  EXPECT_EQ(Count(VelocitySvg({"teb", "dwa"}, Fixture()), "class=\"limit\""),
            0);

  Scenario sc = LoadScenarioFile(std::string(TEBVS_SOURCE_DIR) +
                                 "/examples/paper_experiment.json")
                    .value();
  sc.problem.obstacles = EveryKindProblem().obstacles;
  std::vector<RunResult> runs = Fixture();
  for (RunResult& r : runs)
    for (TraceSample& s : r.trace) s.clearance = 1.0 - s.t;
  const std::string paths = PathsSvg(sc, {"teb", "dwa"}, runs);
  const std::vector<std::string> entries = SvgLegendEntries(paths);
  for (const char* entry :
       {"obstacles (at t = 0)", "moving obstacle, 0.2 s", "global path", "teb",
        "dwa", "other seeds (thin)", "dots: every 0.2 s", "start", "goal",
        "footprint", "collision (0 m)"}) {
    EXPECT_GE(std::count(entries.begin(), entries.end(), entry), 1) << entry;
  }
  EXPECT_NE(paths.find(">Clearance over time (first seed)<"),
            std::string::npos);
  EXPECT_NE(paths.find(">clearance [m]<"), std::string::npos);
}

// The ADMM history plot: residuals and rho per iteration, the tolerances each
// iteration was tested against dashed, the dual residual where it was
// measured (-1: not), every series in the legend.
TEST(Report, AdmmHistorySvgDrawsResidualsToleranceAndRho) {
  Result r;
  r.method = Method::kTebVs;
  r.status = PlanStatus::kIterationLimit;
  r.admm_history = {{1, 0, 0, 1e-1, 0.5, 10, 1, 1e-4, -1, -1, -1},
                    {2, 0, 0, 1e-3, 0.5, 20, 1, 2e-4, -1, -1, -1},
                    {3, 0, 0, 1e-5, 0.5, 40, 1, 1e-4, 3e-3, 1e-2, 1e-2},
                    {4, 0, 0, 2e-5, 0.5, 40, 1, 1e-4, 2e-3, 1e-3, 1e-3}};
  AdmmOptions admm;
  const std::string svg = AdmmHistorySvg(r, admm);
  for (const char* s :
       {">primal residual<",
        ">dual residual rho |J^T dv| (where the primal test passed)<",
        ">primal tolerance<", ">dual tolerance<", ">rho<", "log10 residual",
        "log10 rho", "ADMM iteration", "4 iterations"}) {
    EXPECT_NE(svg.find(s), std::string::npos) << s;
  }
  // Primal tolerance, primal residual and rho of 4 points; dual tolerance and
  // dual residual of 2 (iterations 3 and 4).
  int lines = 0, four = 0, two = 0;
  for (size_t at = svg.find("<polyline"); at != std::string::npos;
       at = svg.find("<polyline", at + 1)) {
    ++lines;
    const size_t q = svg.find("points=\"", at) + 8;
    const std::string pts = svg.substr(q, svg.find('"', q) - q);
    const auto points = std::count(pts.begin(), pts.end(), ',');
    four += points == 4;
    two += points == 2;
  }
  EXPECT_EQ(lines, 5);
  EXPECT_EQ(four, 3);
  EXPECT_EQ(two, 2);
  const std::string flat = AdmmHistorySvg(
      Result{}, admm);  // no history: the options' tolerances, 2 points each
  EXPECT_NE(flat.find(">primal tolerance<"), std::string::npos);
  const std::string none = AdmmHistorySvg(Result(), admm);
  EXPECT_NE(none.find("No ADMM iterations"), std::string::npos);
  EXPECT_EQ(none.find(">primal residual<"), std::string::npos);
}

// A planner that stands still.
class StandStill final : public LocalPlanner {
 public:
  const char* name() const override { return "still"; }
  void Reset() override {}
  StatusOr<PlannerOutput> Compute(const PlannerInput&) override {
    return PlannerOutput();
  }
};

// The pixel coordinates of an SVG circle element.
double Attr(const std::map<std::string, std::string>& e, const char* name) {
  return std::stod(e.at(name));
}

// --plot_cycles' snapshots in paths.svg: a robot at the origin facing a
// circle of radius 0.5 at (2, 0) through a 721-beam laser (beam 360 looks
// straight ahead and returns at (1.5, 0)). Each chosen cycle draws the scan's
// returns and rays, the costmap's lethal cells and the planner's obstacles
// (one element each), told apart by class and colour, with legend entries;
// without snapshots none of them.
TEST(SvgTest, SnapshotsDrawScanCostmapAndThePlannersObstacles) {
  Scenario sc;
  Problem& p = sc.problem;
  p.start.pose = Pose2(0.0, 0.0, 0.0);
  p.goal.pose = Pose2(0.0, 3.0, 0.0);
  Obstacle circle;
  circle.type = Obstacle::Type::kCircle;
  circle.position = {2.0, 0.0};
  circle.radius = 0.5;
  p.obstacles = {circle};
  SimulationOptions& sim = p.config.simulation;
  sim.max_time = 1.0;
  sim.perception = true;
  sim.laser_beams = 721;
  sim.laser_range_std = 0.0;
  StandStill planner;
  SimulateOptions options;
  options.snapshot_cycles = {5, 0, 99};  // 99: beyond the run, left out
  const RunResult run = Simulate(sc, &planner, 1, options).value();
  ASSERT_EQ(run.snapshots.size(), 2u);
  EXPECT_EQ(run.snapshots[0].cycle, 0);
  EXPECT_EQ(run.snapshots[1].cycle, 5);
  size_t hits = 0, cells = 0, obstacles = 0;
  for (const PerceptionSnapshot& snap : run.snapshots) {
    ASSERT_TRUE(snap.has_scan);
    EXPECT_GT(snap.scan_hits.size(), 50u);
    for (const Vec2& h : snap.scan_hits)
      EXPECT_NEAR(std::hypot(h.x - 2.0, h.y), 0.5, 1e-9);
    EXPECT_GT(snap.costmap_cells.size(), 10u);
    EXPECT_EQ(snap.obstacles.size(), snap.costmap_cells.size());  // points
    hits += snap.scan_hits.size();
    cells += snap.costmap_cells.size();
    obstacles += snap.obstacles.size();
  }
  const std::string svg = PathsSvg(sc, {"still"}, {run});
  using tebvs_test::SvgElements;
  const auto hit_dots = SvgElements(svg, "circle", "scan-hit");
  EXPECT_EQ(hit_dots.size(), hits);
  EXPECT_EQ(SvgElements(svg, "path", "scan-rays").size(), 2u);
  EXPECT_EQ(SvgElements(svg, "polygon", "costmap-cell").size(), cells);
  EXPECT_EQ(SvgElements(svg, "circle", "perceived-obstacle").size(), obstacles);
  for (const auto& e : hit_dots) EXPECT_EQ(e.at("fill"), "#2ca02c");
  // The true circle (grey) and the return straight ahead on its near side:
  // (1.5, 0) is the circle's centre less its radius, at the same height. The
  // snapshot panels come after the paths and the clearance plots, each its
  // own group; compare within the first snapshot's.
  const size_t panel = svg.find("What still saw at cycle 0");
  ASSERT_NE(panel, std::string::npos);
  const size_t panel_end = svg.find("What still saw at cycle 5");
  ASSERT_NE(panel_end, std::string::npos);
  const std::string first = svg.substr(panel, panel_end - panel);
  const auto truth = SvgElements(first, "circle", "true-obstacle");
  double cx = 0, cy = 0, r = 0;
  for (const auto& e : truth) {
    if (e.at("fill") == "#888888")
      cx = Attr(e, "cx"), cy = Attr(e, "cy"), r = Attr(e, "r");
  }
  ASSERT_GT(r, 1.0);
  int ahead = 0;
  for (const auto& e : SvgElements(first, "circle", "scan-hit")) {
    if (std::abs(Attr(e, "cx") - (cx - r)) <= 0.02 &&
        std::abs(Attr(e, "cy") - cy) <= 0.02)
      ++ahead;
  }
  EXPECT_EQ(ahead, 1);
  const std::vector<std::string> legend = tebvs_test::SvgLegendEntries(svg);
  for (const char* entry :
       {"true obstacles", "costmap lethal cells", "laser rays", "laser returns",
        "planner's obstacles", "robot (true pose)"})
    EXPECT_NE(std::find(legend.begin(), legend.end(), entry), legend.end())
        << entry;

  // Not asked: none of them.
  RunResult plain = run;
  plain.snapshots.clear();
  const std::string none = PathsSvg(sc, {"still"}, {plain});
  for (const char* cls :
       {"scan-hit", "scan-rays", "costmap-cell", "perceived-obstacle"})
    EXPECT_EQ(none.find(cls), std::string::npos) << cls;
  EXPECT_EQ(none.find("laser returns"), std::string::npos);
  EXPECT_EQ(Simulate(sc, &planner, 1).value().snapshots.size(), 0u);
}

}  // namespace
}  // namespace tebvs
