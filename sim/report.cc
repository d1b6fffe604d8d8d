#include "sim/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "collision/occupancy_map.h"
#include "collision/scene.h"
#include "core/footprint.h"
#include "sim/svg.h"
#include "teb/recovery.h"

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

// Mean and maximum of the obstacles the planner was given per cycle.
ojson ObstaclesSeenJson(const std::vector<const RunResult*>& runs) {
  double sum = 0.0;
  int n = 0, most = 0;
  for (const RunResult* r : runs) {
    for (const TraceSample& t : r->trace) {
      if (!t.has_command) continue;
      sum += t.obstacles_seen;
      ++n;
      most = std::max(most, t.obstacles_seen);
    }
  }
  return {{"mean", n > 0 ? sum / n : 0.0}, {"max", most}};
}

// The perception's wall time per cycle (TraceSample::perception_ms).
ojson PerceptionMsJson(const std::vector<const RunResult*>& runs) {
  std::vector<double> ms;
  for (const RunResult* r : runs) {
    for (const TraceSample& t : r->trace)
      if (t.has_command) ms.push_back(t.perception_ms);
  }
  return TimesJson(TimesOf(ms));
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
          {"variation", VariationJson(m.variation)},
          {"obstacles_seen", ObstaclesSeenJson({&r})},
          {"perception_ms", PerceptionMsJson({&r})}};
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

constexpr const char* kObstacleColor = "#888888";
constexpr const char* kMapCellColor = "#444444";
constexpr const char* kUnknownColor = "#ddd5ea";
constexpr const char* kMovingColor = "#ff7f0e";
constexpr const char* kLimitColor = "#d62728";

// The map's unknown (-1) cells, row runs as boxes; false without any.
bool DrawUnknownCells(const Problem& p, SvgPlot* plot) {
  if (!p.map || p.map->data.empty()) return false;
  const OccupancyGrid g = GridFromSpec(*p.map);
  const double r = g.resolution;
  bool any = false;
  for (int row = 0; row < g.height; ++row) {
    for (int col = 0; col < g.width;) {
      if (g.At(col, row) >= 0) {
        ++col;
        continue;
      }
      const int first = col;
      while (col < g.width && g.At(col, row) < 0) ++col;
      plot->Rect(g.origin.x + first * r, g.origin.y + row * r,
                 g.origin.x + col * r, g.origin.y + (row + 1) * r,
                 kUnknownColor, "shape-rendering=\"crispEdges\"");
      any = true;
    }
  }
  return any;
}

// A shape in world coordinates, translated by `d`: filled, or outlined when
// `fill` is "none".
void DrawShape(const ConvexShape& s, const Vec2& d, const std::string& fill,
               const std::string& stroke, SvgPlot* plot,
               const std::string& attributes = "") {
  std::vector<Vec2> v;
  for (const Vec2& p : s.vertices) v.push_back({p.x + d.x, p.y + d.y});
  if (v.size() == 1) {
    if (s.radius > 0) {
      plot->Circle(v[0], s.radius, fill, stroke, attributes);
    } else {
      plot->Dot(v[0], 3, fill == "none" ? stroke : fill, attributes);
    }
  } else if (v.size() == 2) {
    plot->Polyline(v, fill == "none" ? stroke : fill, 3, "", attributes);
  } else {
    plot->Polygon(v, fill, stroke, attributes);
  }
}

// A step of about eight marks over `horizon` seconds: 1, 2 or 5 x 10^k.
double TimeStep(double horizon) {
  const double raw = std::max(horizon, 1e-3) / 8.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

// A moving obstacle along its path over [0, horizon]: the path dashed, its
// outline and a "t = X s" label at every time mark.
void DrawMovingObstacle(const SceneObstacle& o, double horizon, SvgPlot* plot) {
  const Vec2 c = o.shape.vertices[0];
  const double step = TimeStep(horizon);
  plot->Polyline(
      {c, {c.x + o.velocity.x * horizon, c.y + o.velocity.y * horizon}},
      kMovingColor, 1.5, "4,2", "class=\"moving-path\"");
  for (double t = step; t <= horizon + 1e-9; t += step) {
    const Vec2 d{o.velocity.x * t, o.velocity.y * t};
    DrawShape(o.shape, d, "none", kMovingColor, plot);
    char label[32];
    std::snprintf(label, sizeof label, "t = %g s", t);
    plot->Text({c.x + d.x, c.y + d.y}, label,
               "class=\"time-mark\" font-size=\"10\" fill=\"#a04000\"");
  }
}

// The problem's unknown map cells, the scene's obstacles and occupied map
// cells at time 0, and moving obstacles along their path until `horizon`
// [s]; a legend entry for each kind drawn.
void DrawWorld(const Problem& p, const CollisionScene* scene, double horizon,
               SvgPlot* plot) {
  if (DrawUnknownCells(p, plot))
    plot->LegendBox("unknown map cells", kUnknownColor);
  bool obstacles = false, cells = false, moving = false;
  for (int i = 0; scene && i < scene->size(); ++i) {
    const SceneObstacle& o = scene->obstacle(i);
    DrawShape(o.shape, {0, 0}, o.source < 0 ? kMapCellColor : kObstacleColor,
              "none", plot);
    (o.source < 0 ? cells : obstacles) = true;
    if (o.dynamic) {
      DrawMovingObstacle(o, horizon, plot);
      moving = true;
    }
  }
  if (obstacles) plot->LegendBox("obstacles (at t = 0)", kObstacleColor);
  if (cells) plot->LegendBox("occupied map cells", kMapCellColor);
  if (moving)
    plot->Legend("moving obstacle, " + Fmt("%g", TimeStep(horizon)) + " s",
                 kMovingColor, "4,2");
}

// Dashed lines at `lo` and `hi` over [0, t1] with one legend entry; a limit
// of 0 (none set) is not drawn.
void LimitLines(double t1, double lo, double hi, const std::string& color,
                const std::string& label, SvgPlot* plot) {
  bool any = false;
  for (double y : {lo, hi}) {
    if (y == 0 || !std::isfinite(y)) continue;
    plot->Polyline({{0.0, y}, {t1, y}}, color, 1.2, "6,3", "class=\"limit\"");
    any = true;
  }
  if (any) plot->Legend(label, color, "6,3");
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
     [](const TraceSample& s) { return std::to_string(s.plan_iterations); }},
    {"plan_clearance_excess",
     [](const TraceSample& s) {
       return s.has_command && s.plan_clearance_excess >= 0
                  ? Fmt("%.6g", s.plan_clearance_excess)
                  : std::string();
     }},
    {"obstacles_seen",
     [](const TraceSample& s) {
       return s.has_command ? std::to_string(s.obstacles_seen) : std::string();
     }},
    {"localization_error",
     [](const TraceSample& s) {
       return s.has_command ? Fmt("%.6f", s.localization_error) : std::string();
     }},
    {"latency",
     [](const TraceSample& s) {
       return s.has_command ? Fmt("%.6f", s.latency) : std::string();
     }},
    {"perception_ms",
     [](const TraceSample& s) {
       return s.has_command ? Fmt("%.4f", s.perception_ms) : std::string();
     }},
    {"recovery", [](const TraceSample& s) {
       return s.has_command ? RecoveryActionsName(s.recovery) : std::string();
     }}};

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
    std::vector<const RunResult*> mine;
    for (const RunResult& r : runs) {
      if (r.planner != name) continue;
      rs.push_back(MetricsJson(r));
      mine.push_back(&r);
    }
    p["summary"]["obstacles_seen"] = ObstaclesSeenJson(mine);
    p["summary"]["perception_ms"] = PerceptionMsJson(mine);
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

namespace {

// The last sample time of all runs (at least 1 s).
double Horizon(const std::vector<RunResult>& runs) {
  double t1 = 1.0;
  for (const RunResult& r : runs)
    if (!r.trace.empty()) t1 = std::max(t1, r.trace.back().t);
  return t1;
}

// Each planner's paths (its first seed bold with a dot every `step` s, other
// seeds thin) and its final footprint.
void DrawRuns(const std::vector<std::string>& planners,
              const std::vector<RunResult>& runs, const Footprint& fp,
              double step, SvgPlot* plot) {
  bool several = false;
  for (size_t k = 0; k < planners.size(); ++k) {
    const std::string color = SvgPlot::Color(static_cast<int>(k));
    bool first = true;
    for (const RunResult& r : runs) {
      if (r.planner != planners[k]) continue;
      std::vector<Vec2> pts;
      for (const TraceSample& s : r.trace) pts.push_back(s.pose.position());
      plot->Polyline(pts, color, first ? 2.0 : 0.6);
      if (first && !r.trace.empty()) {
        DrawFootprint(fp, r.trace.back().pose, color, plot);
        double next = 0.0;
        for (const TraceSample& s : r.trace) {
          if (s.t + 1e-9 < next) continue;
          plot->Dot(s.pose.position(), 2.5, color);
          next += step;
        }
      }
      several = several || !first;
      first = false;
    }
    plot->Legend(planners[k], color);
  }
  if (several) plot->Legend("other seeds (thin)", "#bbbbbb");
  plot->Legend("dots: every " + Fmt("%g", step) + " s", "#555");
}

// Clearance of the true pose over time, the first seed of each planner, with
// the collision line at 0.
SvgPlot ClearancePlot(const std::vector<std::string>& planners,
                      const std::vector<RunResult>& runs, double t1) {
  std::vector<std::vector<Vec2>> lines(planners.size());
  double c1 = 0.5;
  for (size_t k = 0; k < planners.size(); ++k) {
    for (const RunResult& r : runs) {
      if (r.planner != planners[k]) continue;
      for (const TraceSample& s : r.trace) {
        if (!std::isfinite(s.clearance)) continue;
        lines[k].push_back({s.t, s.clearance});
        c1 = std::max(c1, s.clearance);
      }
      break;
    }
  }
  SvgPlot::Options o;
  o.width = 900;
  o.height = 300;
  o.title = "Clearance over time (first seed)";
  o.x_label = "t [s]";
  o.y_label = "clearance [m]";
  SvgPlot plot(o, 0.0, t1, -0.05, std::min(c1, 5.0) + 0.05);
  for (size_t k = 0; k < planners.size(); ++k) {
    plot.Polyline(lines[k], SvgPlot::Color(static_cast<int>(k)), 1.5);
    plot.Legend(planners[k], SvgPlot::Color(static_cast<int>(k)));
  }
  plot.Polyline({{0.0, 0.0}, {t1, 0.0}}, kLimitColor, 1.2, "6,3",
                "class=\"limit\"");
  plot.Legend("collision (0 m)", kLimitColor, "6,3");
  return plot;
}

constexpr const char* kScanRayColor = "#b8e0b8";
constexpr const char* kScanHitColor = "#2ca02c";
constexpr const char* kCostmapCellColor = "#f2a0a0";
constexpr const char* kPerceivedColor = "#1f3fbf";

// One obstacle of a planner's list, outlined (class "perceived-obstacle"); a
// moving one with its velocity over 1 s dashed.
void DrawPerceived(const Obstacle& o, SvgPlot* plot) {
  const std::string cls = "class=\"perceived-obstacle\"";
  Vec2 centre = o.position;
  switch (o.type) {
    case Obstacle::Type::kPoint:
      plot->Ring(o.position, 2.5, kPerceivedColor, cls);
      break;
    case Obstacle::Type::kCircle:
      plot->Circle(o.position, o.radius, "none", kPerceivedColor, cls);
      break;
    case Obstacle::Type::kSegment:
      plot->Polyline({o.start, o.end}, kPerceivedColor, 1.5, "", cls);
      centre = {0.5 * (o.start.x + o.end.x), 0.5 * (o.start.y + o.end.y)};
      break;
    case Obstacle::Type::kPolygon: {
      plot->Polygon(o.vertices, "none", kPerceivedColor, cls);
      break;
    }
  }
  if (o.dynamic)
    plot->Polyline({centre, {centre.x + o.velocity.x, centre.y + o.velocity.y}},
                   kPerceivedColor, 1.2, "3,2", "class=\"perceived-velocity\"");
}

// One snapshot of a run over the world's bounds `b`: the true obstacles at
// its time (grey), the costmap's lethal cells, the laser's rays and returns,
// the planner's obstacle list outlined, and the robot.
SvgPlot SnapshotPlot(const Scenario& sc, const CollisionScene* world,
                     const RunResult& run, const PerceptionSnapshot& snap,
                     const Bounds& b) {
  SvgPlot::Options opt;
  opt.width = 900;
  opt.height = 640;
  opt.equal_aspect = true;
  opt.title =
      "What " + run.planner + " saw at cycle " + std::to_string(snap.cycle) +
      " (t = " + Fmt("%.1f", snap.t) + " s, seed " + std::to_string(run.seed) +
      ")\n" + std::to_string(snap.obstacles.size()) +
      " obstacles given to the planner" +
      (snap.has_scan
           ? ", " + std::to_string(snap.scan_hits.size()) + " laser returns, " +
                 std::to_string(snap.costmap_cells.size()) +
                 " lethal costmap cells"
           : std::string(" (the exact world: perception off)"));
  opt.x_label = "x [m]";
  opt.y_label = "y [m]";
  SvgPlot plot(opt, b.x0, b.x1, b.y0, b.y1);
  if (DrawUnknownCells(sc.problem, &plot))
    plot.LegendBox("unknown map cells", kUnknownColor);
  bool obstacles = false, cells = false;
  for (int i = 0; world && i < world->size(); ++i) {
    const SceneObstacle& o = world->obstacle(i);
    const Vec2 d = o.dynamic
                       ? Vec2{o.velocity.x * snap.t, o.velocity.y * snap.t}
                       : Vec2{0.0, 0.0};
    DrawShape(o.shape, d, o.source < 0 ? kMapCellColor : kObstacleColor, "none",
              &plot, "class=\"true-obstacle\"");
    (o.source < 0 ? cells : obstacles) = true;
  }
  if (obstacles) plot.LegendBox("true obstacles", kObstacleColor);
  if (cells) plot.LegendBox("occupied map cells", kMapCellColor);
  // The costmap's cells, turned into the planner's frame.
  const double h = 0.5 * snap.cell_size;
  const double c = std::cos(snap.cell_angle), s = std::sin(snap.cell_angle);
  for (const Vec2& m : snap.costmap_cells) {
    std::vector<Vec2> sq;
    for (const Vec2& k : {Vec2{-h, -h}, Vec2{h, -h}, Vec2{h, h}, Vec2{-h, h}})
      sq.push_back({m.x + c * k.x - s * k.y, m.y + s * k.x + c * k.y});
    plot.Polygon(sq, kCostmapCellColor, "none",
                 "class=\"costmap-cell\" fill-opacity=\"0.8\"");
  }
  if (!snap.costmap_cells.empty())
    plot.LegendBox("costmap lethal cells", kCostmapCellColor);
  if (snap.has_scan) {
    std::vector<std::pair<Vec2, Vec2>> rays;
    for (const Vec2& p : snap.scan_hits)
      rays.push_back({snap.scan_origin.position(), p});
    plot.Segments(rays, kScanRayColor, 0.5, "class=\"scan-rays\"");
    for (const Vec2& p : snap.scan_hits)
      plot.Dot(p, 1.5, kScanHitColor, "class=\"scan-hit\"");
    plot.Legend("laser rays", kScanRayColor);
    plot.Legend("laser returns", kScanHitColor);
  }
  for (const Obstacle& o : snap.obstacles) DrawPerceived(o, &plot);
  if (!snap.obstacles.empty())
    plot.Legend("planner's obstacles", kPerceivedColor);
  const Footprint fp = Footprint::From(sc.problem.config.robot.footprint);
  DrawFootprint(fp, snap.pose, "black", &plot);
  plot.Arrow(snap.pose, 0.4, "black");
  plot.Dot(snap.pose.position(), 2.5, "black", "class=\"snapshot-robot\"");
  plot.Legend("robot (true pose)", "black");
  return plot;
}

}  // namespace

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
  const double t1 = Horizon(runs);
  DrawWorld(sc.problem, world.get(), t1, &plot);
  if (!sc.global_path.empty()) {
    plot.Polyline(sc.global_path, "#999999", 1.5, "6,4");
    plot.Legend("global path", "#999999", "6,4");
  }
  const Footprint fp = Footprint::From(sc.problem.config.robot.footprint);
  DrawFootprint(fp, sc.problem.start.pose, "black", &plot);
  DrawFootprint(fp, sc.problem.goal.pose, kGoalColor, &plot);
  plot.Arrow(sc.problem.start.pose, 0.5, "black");
  plot.Arrow(sc.problem.goal.pose, 0.5, kGoalColor);
  DrawRuns(planners, runs, fp, TimeStep(t1), &plot);
  plot.Legend("start", "black");
  plot.Legend("goal", kGoalColor);
  plot.Legend("footprint", "#555");
  const SvgPlot clearance = ClearancePlot(planners, runs, t1);
  // The snapshots of each planner's first run (--plot_cycles).
  std::vector<SvgPlot> snapshots;
  for (const std::string& planner : planners) {
    for (const RunResult& r : runs) {
      if (r.planner != planner) continue;
      for (const PerceptionSnapshot& snap : r.snapshots)
        snapshots.push_back(SnapshotPlot(sc, world.get(), r, snap, b));
      break;
    }
  }
  std::vector<const SvgPlot*> plots = {&plot, &clearance};
  for (const SvgPlot& p : snapshots) plots.push_back(&p);
  return SvgPlot::Document(plots);
}

std::string VelocitySvg(const std::vector<std::string>& planners,
                        const std::vector<RunResult>& runs) {
  return VelocitySvg(planners, runs, std::nullopt);
}

std::string VelocitySvg(const std::vector<std::string>& planners,
                        const std::vector<RunResult>& runs,
                        const std::optional<RobotOptions>& robot) {
  const double t1 = Horizon(runs);
  double v0 = 0.0, v1 = 0.0, w0 = 0.0, w1 = 0.0;
  for (const RunResult& r : runs) {
    for (const TraceSample& s : r.trace) {
      v0 = std::min(v0, s.command.v), v1 = std::max(v1, s.command.v);
      w0 = std::min(w0, s.command.omega), w1 = std::max(w1, s.command.omega);
    }
  }
  if (robot) {
    v0 = std::min(v0, -robot->max_vel_x_backwards);
    v1 = std::max(v1, robot->max_vel_x);
    w0 = std::min(w0, -robot->max_vel_theta);
    w1 = std::max(w1, robot->max_vel_theta);
  }
  SvgPlot::Options ov;
  ov.height = 320;
  ov.title = "Commanded linear velocity (first seed)";
  if (robot) ov.title += "; dashed: max_vel_x, -max_vel_x_backwards";
  ov.x_label = "t [s]";
  ov.y_label = "v [m/s]";
  SvgPlot pv(ov, 0.0, t1, v0 - 0.05, v1 + 0.05);
  SvgPlot::Options ow = ov;
  ow.title = "Commanded angular velocity (first seed)";
  if (robot) ow.title += "; dashed: +-max_vel_theta";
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
  if (robot) {
    LimitLines(t1, -robot->max_vel_x_backwards, robot->max_vel_x, kLimitColor,
               "v limits", &pv);
    LimitLines(t1, -robot->max_vel_theta, robot->max_vel_theta, kLimitColor,
               "omega limits", &pw);
  }
  return SvgPlot::Document({&pv, &pw});
}

namespace {

constexpr const char* kCandidateColor = "#ff7f0e";

// The trajectory over the world: footprints along it, pose arrows, the goal.
SvgPlot SolutionMap(const Problem& problem, const Result& result,
                    const std::string& title = "") {
  const std::shared_ptr<const CollisionScene> world = WorldOf(problem);
  Bounds b;
  AddWorldBounds(problem, world.get(), &b);
  for (const TrajectoryPoint& p : result.trajectory) b.Add(p.x, p.y);
  for (const CandidateBand& c : result.candidates)
    for (const TrajectoryPoint& p : c.trajectory) b.Add(p.x, p.y);
  for (const Vec2& p : problem.via_points) b.Add(p);
  b.Pad(0.5);
  SvgPlot::Options opt;
  opt.width = 900;
  opt.height = 600;
  opt.equal_aspect = true;
  opt.title = !title.empty()
                  ? title
                  : std::string("Solution (") + MethodName(result.method) +
                        ", " + PlanStatusName(result.status) + ")";
  opt.x_label = "x [m]";
  opt.y_label = "y [m]";
  SvgPlot plot(opt, b.x0, b.x1, b.y0, b.y1);
  const double t1 = result.trajectory.empty()
                        ? 1.0
                        : std::max(1.0, result.trajectory.back().t);
  DrawWorld(problem, world.get(), t1, &plot);
  if (!problem.initial_path.empty()) {
    plot.Polyline(problem.initial_path, "#999999", 1.5, "6,4");
    plot.Legend("initial path", "#999999", "6,4");
  }
  for (const Vec2& v : problem.via_points) plot.Dot(v, 4, "#9467bd");
  if (!problem.via_points.empty()) plot.Legend("via-points", "#9467bd");
  // Planning in distinctive topologies: the bands not chosen, thin and
  // dashed (dropped ones dotted); the chosen one is the trajectory below.
  bool other_bands = false;
  for (const CandidateBand& c : result.candidates) {
    if (c.chosen || c.trajectory.empty()) continue;
    std::vector<Vec2> band;
    for (const TrajectoryPoint& p : c.trajectory) band.push_back({p.x, p.y});
    plot.Polyline(band, kCandidateColor, 1.2, c.dropped.empty() ? "5,3" : "1,3",
                  "class=\"candidate\"");
    other_bands = true;
  }
  if (other_bands)
    plot.Legend("other homotopy classes (dotted: dropped)", kCandidateColor,
                "5,3");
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
  return plot;
}

// One series over time per plot: a step function of the segment values.
struct Series {
  std::string label;
  std::vector<Vec2> points;
  double lo_limit = 0, hi_limit = 0;
  std::string limit_label;
};

SvgPlot SeriesPlot(const std::string& title, const std::string& y_label,
                   const std::vector<Series>& series, double t1) {
  double y0 = 0, y1 = 0;
  for (const Series& s : series) {
    for (const Vec2& p : s.points)
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    y0 = std::min(y0, s.lo_limit), y1 = std::max(y1, s.hi_limit);
  }
  SvgPlot::Options o;
  o.width = 900;
  o.height = 260;
  o.title = title;
  o.x_label = "t [s]";
  o.y_label = y_label;
  const double m = 0.05 * std::max(1e-3, y1 - y0) + 0.02;
  SvgPlot plot(o, 0.0, t1, y0 - m, y1 + m);
  for (size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    plot.Polyline(s.points, SvgPlot::Color(static_cast<int>(k)), 1.5);
    plot.Legend(s.label, SvgPlot::Color(static_cast<int>(k)));
    LimitLines(t1, s.lo_limit, s.hi_limit, SvgPlot::Color(static_cast<int>(k)),
               s.limit_label, &plot);
  }
  return plot;
}

}  // namespace

std::string CandidatesSvg(const Problem& problem, const Result& result,
                          const std::string& title) {
  const SvgPlot map = SolutionMap(problem, result, title);
  return SvgPlot::Document({&map});
}

std::string SolutionSvg(const Problem& problem, const Result& result) {
  const SvgPlot map = SolutionMap(problem, result);
  const RobotOptions& robot = problem.config.robot;
  const std::vector<TrajectoryPoint>& tr = result.trajectory;
  double t1 = 1e-3;
  Series v{
      "v [m/s]", {}, -robot.max_vel_x_backwards, robot.max_vel_x, "v limits"};
  Series vy{"vy [m/s]", {}, -robot.max_vel_y, robot.max_vel_y, "vy limits"};
  Series w{"omega [rad/s]",
           {},
           -robot.max_vel_theta,
           robot.max_vel_theta,
           "omega limits"};
  Series a{"a [m/s^2]", {}, -robot.acc_lim_x, robot.acc_lim_x, "a limits"};
  Series alpha{"alpha [rad/s^2]",
               {},
               -robot.acc_lim_theta,
               robot.acc_lim_theta,
               "alpha limits"};
  for (size_t i = 0; i + 1 < tr.size(); ++i) {
    const double tn = tr[i + 1].t;
    v.points.push_back({tr[i].t, tr[i].v}), v.points.push_back({tn, tr[i].v});
    vy.points.push_back({tr[i].t, tr[i].vy}),
        vy.points.push_back({tn, tr[i].vy});
    w.points.push_back({tr[i].t, tr[i].omega}),
        w.points.push_back({tn, tr[i].omega});
    t1 = std::max(t1, tn);
    // Accelerations between segment midpoints (finite differences).
    if (i + 2 < tr.size()) {
      const double dt = 0.5 * (tr[i + 2].t - tr[i].t);
      if (dt <= 0) continue;
      a.points.push_back({tn, (tr[i + 1].v - tr[i].v) / dt});
      alpha.points.push_back({tn, (tr[i + 1].omega - tr[i].omega) / dt});
    }
  }
  std::vector<Series> vel = {v};
  if (robot.kinematics == Kinematics::kOmni) vel.push_back(vy);
  const SvgPlot pv = SeriesPlot(
      "Velocity along the trajectory; dashed: max_vel_x, -max_vel_x_backwards" +
          std::string(vel.size() > 1 ? ", +-max_vel_y" : ""),
      "v [m/s]", vel, t1);
  const SvgPlot pw = SeriesPlot("Angular velocity; dashed: +-max_vel_theta",
                                "omega [rad/s]", {w}, t1);
  const SvgPlot pa = SeriesPlot(
      "Acceleration (finite differences); dashed: +-acc_lim_x, "
      "+-acc_lim_theta",
      "a [m/s^2] / alpha [rad/s^2]", {a, alpha}, t1);
  return SvgPlot::Document({&map, &pv, &pw, &pa});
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
    if (it.jt_dual_residual >= 0) {
      add(&s.dual, x, it.jt_dual_residual);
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
    res.Legend("dual residual rho |J^T dv| (where the primal test passed)",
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
