#include "sim/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "collision/scene.h"
#include "core/footprint.h"
#include "sim/svg.h"

namespace tebvs {
namespace {

using ojson = nlohmann::ordered_json;

// Not one of SvgPlot::Color()'s series colours.
constexpr const char* kGoalColor = "#e377c2";

ojson Optional(const std::optional<double>& v) {
  return v ? ojson(*v) : ojson(nullptr);
}

ojson VariationJson(
    const std::array<VariationStats, kVariationSeriesCount>& v) {
  ojson j = ojson::object();
  for (int k = 0; k < kVariationSeriesCount; ++k) {
    j[VariationSeriesName(VariationSeries(k))] = {{"count", v[k].count},
                                                  {"mean", v[k].mean},
                                                  {"std", v[k].stddev},
                                                  {"variance", v[k].variance}};
  }
  return j;
}

ojson TimesJson(const TimeStats& t) {
  return {{"mean", t.mean}, {"p50", t.p50}, {"p95", t.p95}, {"max", t.max}};
}

ojson MetricsJson(const RunResult& r) {
  const RunMetrics& m = r.metrics;
  return {{"seed", r.seed},
          {"outcome", OutcomeName(m.outcome)},
          {"reached", m.reached},
          {"time_to_goal", m.reached ? ojson(m.time) : ojson(nullptr)},
          {"time", m.time},
          {"end_position_error", m.end_position_error},
          {"end_heading_error", m.end_heading_error},
          {"path_length", m.path_length},
          {"min_clearance", Optional(m.min_clearance)},
          {"collisions", m.collisions},
          {"cycles", m.cycles},
          {"failed_plans", m.failed_plans},
          {"planning_ms", TimesJson(m.plan_ms)},
          {"variation", VariationJson(m.variation)}};
}

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// Shortest of %.4g, or "-" for none.
std::string G(const std::optional<double>& v) {
  return v ? Fmt("%.4g", *v) : "-";
}

// Bounds of everything drawn: obstacles (static at t = 0), map, points.
struct Bounds {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0,
         y1 = -x0;
  void Add(double x, double y) {
    x0 = std::min(x0, x), x1 = std::max(x1, x);
    y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  void Add(const Vec2& p) { Add(p.x, p.y); }
  void Pad(double m) { x0 -= m, x1 += m, y0 -= m, y1 += m; }
};

// The problem's obstacles and occupied map cells (a map_server map loaded),
// as the collision scene holds them; null without any.
std::shared_ptr<const CollisionScene> WorldOf(const Problem& problem) {
  StatusOr<std::shared_ptr<const CollisionScene>> scene =
      CollisionScene::BuildIfAny(problem);
  return scene.ok() ? *scene : nullptr;
}

// The bounds of the scene's shapes at time 0, the start and the goal.
void AddWorldBounds(const Problem& p, const CollisionScene* scene, Bounds* b) {
  for (int i = 0; scene && i < scene->size(); ++i) {
    const ConvexShape& s = scene->obstacle(i).shape;
    for (const Vec2& v : s.vertices) {
      b->Add(v.x - s.radius, v.y - s.radius);
      b->Add(v.x + s.radius, v.y + s.radius);
    }
  }
  b->Add(p.start.pose.position());
  b->Add(p.goal.pose.position());
}

// The scene's obstacles (map cell runs darker), drawn at time 0; moving ones
// with their velocity as a dashed arrow (1 s long).
void DrawWorld(const CollisionScene* scene, SvgPlot* plot) {
  for (int i = 0; scene && i < scene->size(); ++i) {
    const SceneObstacle& o = scene->obstacle(i);
    const std::string fill = o.source < 0 ? "#444444" : "#888888";
    const ConvexShape& s = o.shape;
    if (s.vertices.size() == 1) {
      if (s.radius > 0) {
        plot->Circle(s.vertices[0], s.radius, fill);
      } else {
        plot->Dot(s.vertices[0], 3, fill);
      }
    } else if (s.vertices.size() == 2) {
      plot->Polyline(s.vertices, fill, 3);
    } else {
      plot->Polygon(s.vertices, fill);
    }
    if (o.dynamic) {
      const Vec2 c = s.vertices[0];
      plot->Polyline({c, {c.x + o.velocity.x, c.y + o.velocity.y}}, "#ff7f0e",
                     2, "4,2");
    }
  }
}

void DrawFootprint(const Footprint& fp, const Pose2& pose,
                   const std::string& color, SvgPlot* plot) {
  const double c = std::cos(pose.theta()), s = std::sin(pose.theta());
  auto world = [&](const Vec2& v) {
    return Vec2{pose.x() + c * v.x - s * v.y, pose.y() + s * v.x + c * v.y};
  };
  for (const ConvexShape& part : fp.parts) {
    if (part.vertices.size() == 1) {
      if (part.radius > 0)
        plot->Circle(world(part.vertices[0]), part.radius, "none", color);
    } else {
      std::vector<Vec2> pts;
      for (const Vec2& v : part.vertices) pts.push_back(world(v));
      if (pts.size() >= 3) pts.push_back(pts[0]);
      plot->Polyline(pts, color, 1);
    }
  }
}

// A Markdown table's header line and its separator.
template <typename Column, size_t N>
std::string MarkdownHeader(const Column (&columns)[N]) {
  std::string head = "|", rule = "|";
  for (const Column& c : columns) {
    head += std::string(" ") + c.header + " |";
    rule += " --- |";
  }
  return head + "\n" + rule + "\n";
}

std::string MarkdownRow(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const std::string& c : cells) row += " " + c + " |";
  return row + "\n";
}

// report.md's summary table: one row per planner.
struct SummaryColumn {
  const char* header;
  std::string (*value)(const PlannerSummary& s);
};
const SummaryColumn kSummaryColumns[] = {
    {"planner", [](const PlannerSummary& s) { return s.planner; }},
    {"success",
     [](const PlannerSummary& s) { return Fmt("%.2f", s.success_rate); }},
    {"collision",
     [](const PlannerSummary& s) { return Fmt("%.2f", s.collision_rate); }},
    {"timeout",
     [](const PlannerSummary& s) { return Fmt("%.2f", s.timeout_rate); }},
    {"time to goal [s]",
     [](const PlannerSummary& s) { return G(s.mean_time_to_goal); }},
    {"end error [m]",
     [](const PlannerSummary& s) {
       return Fmt("%.4f", s.mean_end_position_error);
     }},
    {"end heading error [rad]",
     [](const PlannerSummary& s) {
       return Fmt("%.4f", s.mean_end_heading_error);
     }},
    {"path [m]",
     [](const PlannerSummary& s) { return Fmt("%.2f", s.mean_path_length); }},
    {"min clearance [m]",
     [](const PlannerSummary& s) { return G(s.min_clearance); }},
    {"failed plans",
     [](const PlannerSummary& s) { return std::to_string(s.failed_plans); }},
    {"plan mean / p50 / p95 / max [ms]", [](const PlannerSummary& s) {
       return Fmt("%.2f", s.plan_ms.mean) + " / " + Fmt("%.2f", s.plan_ms.p50) +
              " / " + Fmt("%.2f", s.plan_ms.p95) + " / " +
              Fmt("%.2f", s.plan_ms.max);
     }}};

// The paper's Table I: its rows in its order, each a variation series.
struct VariationRow {
  const char* label;
  VariationSeries series;
};
const VariationRow kTableIRows[] = {
    {"angular velocity, rotation", kDomegaRotation},
    {"linear velocity, rotation", kDvRotation},
    {"angular velocity, linear motion", kDomegaLinear},
    {"linear velocity, linear motion", kDvLinear}};

// report.md's Table I: one row per series and planner.
struct VariationColumn {
  const char* header;
  std::string (*value)(const VariationRow& row, const PlannerSummary& s);
};
const VariationColumn kVariationColumns[] = {
    {"variation", [](const VariationRow& r,
                     const PlannerSummary&) { return std::string(r.label); }},
    {"planner",
     [](const VariationRow&, const PlannerSummary& s) { return s.planner; }},
    {"pairs",
     [](const VariationRow& r, const PlannerSummary& s) {
       return std::to_string(s.variation[r.series].count);
     }},
    {"mean",
     [](const VariationRow& r, const PlannerSummary& s) {
       return Fmt("%.5g", s.variation[r.series].mean);
     }},
    {"standard deviation",
     [](const VariationRow& r, const PlannerSummary& s) {
       return Fmt("%.5g", s.variation[r.series].stddev);
     }},
    {"variance", [](const VariationRow& r, const PlannerSummary& s) {
       return Fmt("%.5g", s.variation[r.series].variance);
     }}};

// trace_*.csv: one row per sample.
struct TraceColumn {
  const char* name;
  std::string (*value)(const TraceSample& s);
};
const TraceColumn kTraceColumns[] = {
    {"t", [](const TraceSample& s) { return Fmt("%.3f", s.t); }},
    {"x", [](const TraceSample& s) { return Fmt("%.6f", s.pose.x()); }},
    {"y", [](const TraceSample& s) { return Fmt("%.6f", s.pose.y()); }},
    {"theta", [](const TraceSample& s) { return Fmt("%.6f", s.pose.theta()); }},
    {"v", [](const TraceSample& s) { return Fmt("%.6f", s.v); }},
    {"vy", [](const TraceSample& s) { return Fmt("%.6f", s.vy); }},
    {"omega", [](const TraceSample& s) { return Fmt("%.6f", s.omega); }},
    {"v_cmd", [](const TraceSample& s) { return Fmt("%.6f", s.command.v); }},
    {"vy_cmd", [](const TraceSample& s) { return Fmt("%.6f", s.command.vy); }},
    {"omega_cmd",
     [](const TraceSample& s) { return Fmt("%.6f", s.command.omega); }},
    {"planning_ms",
     [](const TraceSample& s) { return Fmt("%.4f", s.planning_ms); }},
    {"phase",
     [](const TraceSample& s) {
       return std::string(s.has_command ? MotionPhaseName(s.phase) : "end");
     }},
    {"clearance",
     [](const TraceSample& s) {
       return std::isfinite(s.clearance) ? Fmt("%.6f", s.clearance)
                                         : std::string();
     }},
    {"plan_ok",
     [](const TraceSample& s) { return std::string(s.plan_ok ? "1" : "0"); }},
    {"plan_status",
     [](const TraceSample& s) {
       return std::string(s.has_command ? PlanStatusName(s.plan_status) : "");
     }},
    {"plan_poses",
     [](const TraceSample& s) { return std::to_string(s.plan_poses); }},
    {"plan_iterations",
     [](const TraceSample& s) { return std::to_string(s.plan_iterations); }}};

}  // namespace

PlannerSummary Summarize(const std::vector<RunResult>& runs,
                         const std::string& planner) {
  PlannerSummary s;
  s.planner = planner;
  std::vector<double> plan_ms;
  VariationSamples pooled;
  double time_sum = 0.0;
  int reached = 0, collided = 0, timed_out = 0;
  for (const RunResult& r : runs) {
    if (r.planner != planner) continue;
    const RunMetrics& m = r.metrics;
    ++s.runs;
    reached += m.outcome == Outcome::kReached;
    collided += m.outcome == Outcome::kCollision;
    timed_out += m.outcome == Outcome::kTimeout;
    if (m.outcome == Outcome::kReached) time_sum += m.time;
    s.mean_end_position_error += m.end_position_error;
    s.mean_end_heading_error += m.end_heading_error;
    s.mean_path_length += m.path_length;
    if (m.min_clearance) {
      s.min_clearance = s.min_clearance
                            ? std::min(*s.min_clearance, *m.min_clearance)
                            : *m.min_clearance;
    }
    s.collisions += m.collisions;
    s.failed_plans += m.failed_plans;
    s.cycles += m.cycles;
    for (const TraceSample& t : r.trace) {
      if (t.has_command) plan_ms.push_back(t.planning_ms);
    }
    const VariationSamples v = CommandVariation(r.trace);
    for (int k = 0; k < kVariationSeriesCount; ++k)
      pooled[k].insert(pooled[k].end(), v[k].begin(), v[k].end());
  }
  if (s.runs == 0) return s;
  s.success_rate = static_cast<double>(reached) / s.runs;
  s.collision_rate = static_cast<double>(collided) / s.runs;
  s.timeout_rate = static_cast<double>(timed_out) / s.runs;
  if (reached > 0) s.mean_time_to_goal = time_sum / reached;
  s.mean_end_position_error /= s.runs;
  s.mean_end_heading_error /= s.runs;
  s.mean_path_length /= s.runs;
  s.plan_ms = TimesOf(plan_ms);
  for (int k = 0; k < kVariationSeriesCount; ++k)
    s.variation[k] = Stats(pooled[k]);
  return s;
}

std::string ReportJson(const Scenario& sc,
                       const std::vector<std::string>& planners,
                       const std::vector<RunResult>& runs) {
  ojson j;
  j["scenario"] = sc.name;
  if (!sc.description.empty()) j["description"] = sc.description;
  if (!sc.source.empty()) j["source"] = sc.source;
  if (!sc.difficulty.empty()) {
    ojson d = ojson::object();
    for (const auto& [k, v] : sc.difficulty) d[k] = v;
    j["difficulty"] = d;
  }
  ojson seeds = ojson::array();
  for (const RunResult& r : runs) {
    if (r.planner == planners.front()) seeds.push_back(r.seed);
  }
  j["seeds"] = seeds;
  const SimulationOptions& sim = sc.problem.config.simulation;
  j["phase_radius"] = sim.phase_radius;
  ojson ps = ojson::object();
  for (const std::string& name : planners) {
    const PlannerSummary s = Summarize(runs, name);
    ojson p;
    p["summary"] = {{"runs", s.runs},
                    {"success_rate", s.success_rate},
                    {"collision_rate", s.collision_rate},
                    {"timeout_rate", s.timeout_rate},
                    {"mean_time_to_goal", Optional(s.mean_time_to_goal)},
                    {"mean_end_position_error", s.mean_end_position_error},
                    {"mean_end_heading_error", s.mean_end_heading_error},
                    {"mean_path_length", s.mean_path_length},
                    {"min_clearance", Optional(s.min_clearance)},
                    {"collisions", s.collisions},
                    {"cycles", s.cycles},
                    {"failed_plans", s.failed_plans},
                    {"planning_ms", TimesJson(s.plan_ms)},
                    {"variation", VariationJson(s.variation)}};
    ojson rs = ojson::array();
    for (const RunResult& r : runs) {
      if (r.planner == name) rs.push_back(MetricsJson(r));
    }
    p["runs"] = rs;
    ps[name] = p;
  }
  j["planners"] = ps;
  return j.dump(1) + "\n";
}

std::string ReportMarkdown(const Scenario& sc,
                           const std::vector<std::string>& planners,
                           const std::vector<RunResult>& runs) {
  std::ostringstream o;
  std::vector<PlannerSummary> sums;
  for (const std::string& p : planners) sums.push_back(Summarize(runs, p));
  const int seeds = sums.empty() ? 0 : sums[0].runs;
  o << "# " << (sc.name.empty() ? "scenario" : sc.name) << "\n\n";
  if (!sc.description.empty()) o << sc.description << "\n\n";
  o << seeds << " run(s) per planner (seeds";
  int shown = 0;
  for (const RunResult& r : runs) {
    if (r.planner == planners.front() && shown++ < 30) o << " " << r.seed;
  }
  o << (shown > 30 ? " ..." : "") << ").\n\n";
  o << MarkdownHeader(kSummaryColumns);
  for (const PlannerSummary& s : sums) {
    std::vector<std::string> cells;
    for (const SummaryColumn& c : kSummaryColumns) cells.push_back(c.value(s));
    o << MarkdownRow(cells);
  }
  o << "\nVelocity variation between consecutive commands (the paper's "
       "Table I; rotation phase: commanded turning radius below "
    << Fmt("%g", sc.problem.config.simulation.phase_radius)
    << " m; pooled over all runs):\n\n"
    << MarkdownHeader(kVariationColumns);
  for (const VariationRow& row : kTableIRows) {
    for (const PlannerSummary& s : sums) {
      std::vector<std::string> cells;
      for (const VariationColumn& c : kVariationColumns)
        cells.push_back(c.value(row, s));
      o << MarkdownRow(cells);
    }
  }
  return o.str();
}

std::string TraceCsv(const RunResult& run) {
  std::string o, sep;
  for (const TraceColumn& c : kTraceColumns) o += sep + c.name, sep = ",";
  o += "\n";
  for (const TraceSample& s : run.trace) {
    sep.clear();
    for (const TraceColumn& c : kTraceColumns) o += sep + c.value(s), sep = ",";
    o += "\n";
  }
  return o;
}

std::string PathsSvg(const Scenario& sc,
                     const std::vector<std::string>& planners,
                     const std::vector<RunResult>& runs) {
  const std::shared_ptr<const CollisionScene> world = WorldOf(sc.problem);
  Bounds b;
  AddWorldBounds(sc.problem, world.get(), &b);
  for (const Vec2& p : sc.global_path) b.Add(p);
  for (const RunResult& r : runs) {
    for (const TraceSample& s : r.trace) b.Add(s.pose.position());
  }
  b.Pad(0.5);
  SvgPlot::Options opt;
  opt.width = 900;
  opt.height = 640;
  opt.equal_aspect = true;
  opt.title = "Paths: " + (sc.name.empty() ? std::string("scenario") : sc.name);
  opt.x_label = "x [m]";
  opt.y_label = "y [m]";
  SvgPlot plot(opt, b.x0, b.x1, b.y0, b.y1);
  DrawWorld(world.get(), &plot);
  if (!sc.global_path.empty()) {
    plot.Polyline(sc.global_path, "#999999", 1.5, "6,4");
    plot.Legend("global path", "#999999", "6,4");
  }
  const Footprint fp = Footprint::From(sc.problem.config.robot.footprint);
  DrawFootprint(fp, sc.problem.start.pose, "black", &plot);
  DrawFootprint(fp, sc.problem.goal.pose, kGoalColor, &plot);
  plot.Arrow(sc.problem.start.pose, 0.5, "black");
  plot.Arrow(sc.problem.goal.pose, 0.5, kGoalColor);
  for (size_t k = 0; k < planners.size(); ++k) {
    const std::string color = SvgPlot::Color(static_cast<int>(k));
    bool first = true;
    for (const RunResult& r : runs) {
      if (r.planner != planners[k]) continue;
      std::vector<Vec2> pts;
      for (const TraceSample& s : r.trace) pts.push_back(s.pose.position());
      plot.Polyline(pts, color, first ? 2.0 : 0.6);
      if (first && !r.trace.empty())
        DrawFootprint(fp, r.trace.back().pose, color, &plot);
      first = false;
    }
    plot.Legend(planners[k], color);
  }
  plot.Legend("start", "black");
  plot.Legend("goal", kGoalColor);
  return SvgPlot::Document({&plot});
}

std::string VelocitySvg(const std::vector<std::string>& planners,
                        const std::vector<RunResult>& runs) {
  double t1 = 1.0, v0 = 0.0, v1 = 0.0, w0 = 0.0, w1 = 0.0;
  for (const RunResult& r : runs) {
    for (const TraceSample& s : r.trace) {
      t1 = std::max(t1, s.t);
      v0 = std::min(v0, s.command.v), v1 = std::max(v1, s.command.v);
      w0 = std::min(w0, s.command.omega), w1 = std::max(w1, s.command.omega);
    }
  }
  SvgPlot::Options ov;
  ov.height = 320;
  ov.title = "Commanded linear velocity (first seed)";
  ov.x_label = "t [s]";
  ov.y_label = "v [m/s]";
  SvgPlot pv(ov, 0.0, t1, v0 - 0.05, v1 + 0.05);
  SvgPlot::Options ow = ov;
  ow.title = "Commanded angular velocity (first seed)";
  ow.y_label = "omega [rad/s]";
  SvgPlot pw(ow, 0.0, t1, w0 - 0.05, w1 + 0.05);
  for (size_t k = 0; k < planners.size(); ++k) {
    const std::string color = SvgPlot::Color(static_cast<int>(k));
    for (const RunResult& r : runs) {
      if (r.planner != planners[k]) continue;
      std::vector<Vec2> v, w;
      for (const TraceSample& s : r.trace) {
        if (!s.has_command) continue;
        v.push_back({s.t, s.command.v});
        w.push_back({s.t, s.command.omega});
      }
      pv.Polyline(v, color, 1.5);
      pw.Polyline(w, color, 1.5);
      break;
    }
    pv.Legend(planners[k], color);
    pw.Legend(planners[k], color);
  }
  return SvgPlot::Document({&pv, &pw});
}

std::string SolutionSvg(const Problem& problem, const Result& result) {
  const std::shared_ptr<const CollisionScene> world = WorldOf(problem);
  Bounds b;
  AddWorldBounds(problem, world.get(), &b);
  for (const TrajectoryPoint& p : result.trajectory) b.Add(p.x, p.y);
  for (const Vec2& p : problem.via_points) b.Add(p);
  b.Pad(0.5);
  SvgPlot::Options opt;
  opt.width = 900;
  opt.height = 600;
  opt.equal_aspect = true;
  opt.title = std::string("Solution (") + MethodName(result.method) + ", " +
              PlanStatusName(result.status) + ")";
  opt.x_label = "x [m]";
  opt.y_label = "y [m]";
  SvgPlot plot(opt, b.x0, b.x1, b.y0, b.y1);
  DrawWorld(world.get(), &plot);
  if (!problem.initial_path.empty()) {
    plot.Polyline(problem.initial_path, "#999999", 1.5, "6,4");
    plot.Legend("initial path", "#999999", "6,4");
  }
  for (const Vec2& v : problem.via_points) plot.Dot(v, 4, "#9467bd");
  if (!problem.via_points.empty()) plot.Legend("via-points", "#9467bd");
  const Footprint fp = Footprint::From(problem.config.robot.footprint);
  std::vector<Vec2> pts;
  const size_t n = result.trajectory.size();
  for (size_t i = 0; i < n; ++i) {
    const TrajectoryPoint& p = result.trajectory[i];
    pts.push_back({p.x, p.y});
    if (i % std::max<size_t>(1, n / 12) == 0 || i + 1 == n)
      DrawFootprint(fp, Pose2(p.x, p.y, p.theta), "#aec7e8", &plot);
  }
  plot.Polyline(pts, SvgPlot::Color(0), 2);
  for (const TrajectoryPoint& p : result.trajectory)
    plot.Arrow(Pose2(p.x, p.y, p.theta), 0.15, SvgPlot::Color(0));
  plot.Legend("trajectory (poses)", SvgPlot::Color(0));
  plot.Legend("footprint", "#aec7e8");
  plot.Arrow(problem.goal.pose, 0.4, kGoalColor);
  plot.Legend("goal", kGoalColor);

  double t1 = 1e-3, v0 = 0, v1 = 0, w0 = 0, w1 = 0;
  std::vector<Vec2> v, w;
  for (size_t i = 0; i + 1 < n; ++i) {
    const TrajectoryPoint& p = result.trajectory[i];
    const double tn = result.trajectory[i + 1].t;
    v.push_back({p.t, p.v}), v.push_back({tn, p.v});
    w.push_back({p.t, p.omega}), w.push_back({tn, p.omega});
    t1 = std::max(t1, tn);
    v0 = std::min(v0, p.v), v1 = std::max(v1, p.v);
    w0 = std::min(w0, p.omega), w1 = std::max(w1, p.omega);
  }
  SvgPlot::Options ov;
  ov.width = 900;
  ov.height = 300;
  ov.title = "Velocity along the trajectory";
  ov.x_label = "t [s]";
  ov.y_label = "v [m/s] / omega [rad/s]";
  SvgPlot pv(ov, 0.0, t1, std::min(v0, w0) - 0.05, std::max(v1, w1) + 0.05);
  pv.Polyline(v, SvgPlot::Color(0), 1.5);
  pv.Polyline(w, SvgPlot::Color(1), 1.5);
  pv.Legend("v [m/s]", SvgPlot::Color(0));
  pv.Legend("omega [rad/s]", SvgPlot::Color(1));
  return SvgPlot::Document({&plot, &pv});
}

namespace {

// log10 series of an ADMM history: residuals, the tolerances each iteration
// was tested against, rho; with their ranges. The dual residual and its
// tolerance exist only where the Jacobian was evaluated (-1 elsewhere).
struct AdmmSeries {
  std::vector<Vec2> primal, dual, primal_tol, dual_tol, rho;
  double lo, hi, rho_lo, rho_hi;
};

double Log10(double v) { return std::log10(std::max(v, 1e-12)); }

AdmmSeries MakeAdmmSeries(const std::vector<AdmmIteration>& h,
                          const AdmmOptions& admm) {
  AdmmSeries s;
  s.lo = std::min(Log10(admm.primal_tolerance), Log10(admm.dual_tolerance));
  s.hi = std::max(Log10(admm.primal_tolerance), Log10(admm.dual_tolerance));
  s.rho_lo = s.rho_hi = Log10(admm.rho);
  auto add = [&s](std::vector<Vec2>* to, double x, double v) {
    to->push_back({x, Log10(v)});
    s.lo = std::min(s.lo, to->back().y);
    s.hi = std::max(s.hi, to->back().y);
  };
  for (const AdmmIteration& it : h) {
    const double x = it.iteration;
    add(&s.primal, x, it.primal_residual);
    add(&s.primal_tol, x, it.primal_tolerance);
    if (it.dual_residual >= 0) {
      add(&s.dual, x, it.dual_residual);
      add(&s.dual_tol, x, it.dual_tolerance);
    }
    s.rho.push_back({x, Log10(it.rho)});
    s.rho_lo = std::min(s.rho_lo, s.rho.back().y);
    s.rho_hi = std::max(s.rho_hi, s.rho.back().y);
  }
  return s;
}

}  // namespace

std::string AdmmHistorySvg(const Result& result, const AdmmOptions& admm) {
  const std::vector<AdmmIteration>& h = result.admm_history;
  const AdmmSeries s = MakeAdmmSeries(h, admm);
  const double n = std::max<double>(1.0, static_cast<double>(h.size()));
  SvgPlot::Options opt;
  opt.height = 360;
  opt.title = "ADMM residuals (" + std::string(PlanStatusName(result.status)) +
              ", " + std::to_string(h.size()) + " iterations)";
  if (h.empty())
    opt.title = "No ADMM iterations (classic TEB or a classic round only)";
  opt.x_label = "ADMM iteration";
  opt.y_label = "log10 residual";
  SvgPlot res(opt, 0.0, n, s.lo - 0.5, s.hi + 0.5);
  // The tolerances as tested (absolute + relative part); the options'
  // absolute ones without a history.
  const double pt = Log10(admm.primal_tolerance);
  const double dt = Log10(admm.dual_tolerance);
  res.Polyline(h.empty() ? std::vector<Vec2>{{0.0, pt}, {n, pt}} : s.primal_tol,
               SvgPlot::Color(0), 1.0, "6,4");
  res.Legend("primal tolerance", SvgPlot::Color(0), "6,4");
  res.Polyline(h.empty() ? std::vector<Vec2>{{0.0, dt}, {n, dt}} : s.dual_tol,
               SvgPlot::Color(1), 1.0, "2,3");
  res.Legend("dual tolerance", SvgPlot::Color(1), "2,3");
  if (!h.empty()) {
    res.Polyline(s.primal, SvgPlot::Color(0));
    res.Legend("primal residual", SvgPlot::Color(0));
    res.Polyline(s.dual, SvgPlot::Color(1));
    res.Legend("dual residual (where the primal test passed)",
               SvgPlot::Color(1));
  }
  SvgPlot::Options ropt = opt;
  ropt.height = 240;
  ropt.title = "Penalty";
  ropt.y_label = "log10 rho";
  SvgPlot pen(ropt, 0.0, n, s.rho_lo - 0.5, s.rho_hi + 0.5);
  if (!h.empty()) {
    pen.Polyline(s.rho, SvgPlot::Color(2));
    pen.Legend("rho", SvgPlot::Color(2));
  }
  return SvgPlot::Document({&res, &pen});
}

}  // namespace tebvs
