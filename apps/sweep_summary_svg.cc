// sweep-summary --svg: a line per method against one parameter (error bars,
// log axis for geometric values), or a heatmap per method over two.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>

#include "apps/sweep_summary.h"
#include "sim/svg.h"

namespace tebvs::app {
namespace {

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

bool IsNumber(const std::string& s) {
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0';
}

// The distinct values of by-column `k` over the groups, in group order
// (numeric), for an axis: positions (the values, their log10, or 0, 1, ...
// for non-numbers) and tick labels.
struct Axis {
  std::vector<std::string> values;
  std::vector<double> positions;
  bool log = false;
  double Of(const std::string& v) const {
    const auto it = std::find(values.begin(), values.end(), v);
    return positions[it - values.begin()];
  }
  std::vector<std::pair<double, std::string>> Ticks() const {
    std::vector<std::pair<double, std::string>> t;
    for (size_t i = 0; i < values.size(); ++i)
      t.push_back({positions[i], values[i]});
    return t;
  }
};
Axis MakeAxis(const std::vector<SummaryGroup>& groups, size_t k,
              bool categories) {
  Axis a;
  for (const SummaryGroup& g : groups)
    if (std::find(a.values.begin(), a.values.end(), g.by_values[k]) ==
        a.values.end())
      a.values.push_back(g.by_values[k]);
  std::sort(a.values.begin(), a.values.end(), [](const auto& x, const auto& y) {
    const double u = std::strtod(x.c_str(), nullptr);
    const double v = std::strtod(y.c_str(), nullptr);
    return u != v ? u < v : x < y;
  });
  bool numeric = !categories;
  std::vector<double> v;
  for (const std::string& s : a.values) {
    numeric = numeric && IsNumber(s);
    v.push_back(std::strtod(s.c_str(), nullptr));
  }
  a.log = numeric && GeometricValues(v);
  for (size_t i = 0; i < v.size(); ++i)
    a.positions.push_back(!numeric ? double(i)
                          : a.log  ? std::log10(v[i])
                                   : v[i]);
  return a;
}

// "what: over what" as two title lines.
std::string TwoLines(std::string title) {
  const size_t colon = title.find(": ");
  if (colon != std::string::npos) title.replace(colon, 2, "\n");
  return title;
}

std::string AxisLabel(const std::string& name, const Axis& a) {
  return name + (a.log ? " (log scale)" : "");
}

std::string YLabel(const SummaryOptions& o) {
  const Objective& obj = o.objectives[0];
  return "mean " + obj.metric + (o.baseline.empty() ? "" : " / baseline") +
         (obj.maximize ? " (max)" : " (min)");
}

// One colour per method, whether or not it has successful rows.
std::map<std::string, const char*> MethodColors(
    const std::vector<SummaryGroup>& groups) {
  std::map<std::string, const char*> out;
  for (const SummaryGroup& g : groups)
    if (!out.count(g.method))
      out[g.method] = SvgPlot::Color(static_cast<int>(out.size()));
  return out;
}

// An x at height `y` for each setting without a successful row; whether any.
bool CrossUnsuccessful(const std::vector<SummaryGroup>& groups,
                       const std::string& metric, const Axis& ax, double y,
                       const std::map<std::string, const char*>& colors,
                       SvgPlot* plot) {
  bool any = false;
  for (const SummaryGroup& g : groups) {
    if (g.objective_mean.count(metric)) continue;
    plot->Text({ax.Of(g.by_values[0]), y}, "x",
               std::string("class=\"no-success\" fill=\"") +
                   colors.at(g.method) + "\"");
    any = true;
  }
  return any;
}

SvgPlot LinePlot(const std::vector<SummaryGroup>& groups,
                 const SummaryOptions& options, const std::string& title) {
  const std::string& metric = options.objectives[0].metric;
  const Axis ax = MakeAxis(groups, 0, false);
  const int best = BestGroup(groups, options.objectives);
  double y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
  std::map<std::string, std::vector<const SummaryGroup*>> lines;
  for (const SummaryGroup& g : groups) {
    const auto m = g.objective_mean.find(metric);
    if (m == g.objective_mean.end()) continue;
    lines[g.method].push_back(&g);
    const double sd = g.objective_stddev.at(metric);
    y0 = std::min(y0, m->second - sd), y1 = std::max(y1, m->second + sd);
  }
  SvgPlot::Options o;
  o.width = 760;
  o.height = 420;
  o.title = TwoLines(title);
  o.x_label = AxisLabel(options.by[0], ax);
  o.y_label = YLabel(options);
  if (ax.log || !IsNumber(ax.values.empty() ? "" : ax.values[0]))
    o.x_ticks = ax.Ticks();
  const double x0 = ax.positions.empty() ? 0 : ax.positions.front();
  const double x1 = ax.positions.empty() ? 1 : ax.positions.back();
  const double mx = 0.1 * (x1 - x0) + (x1 == x0 ? 0.5 : 0),
               my = 0.1 * (y1 - y0);
  SvgPlot plot(o, x0 - mx, x1 + mx, y0 - my, y1 + my);
  const std::map<std::string, const char*> colors = MethodColors(groups);
  const bool crossed =
      CrossUnsuccessful(groups, metric, ax,
                        std::isfinite(y0) ? y0 - 0.5 * my : 0.0, colors, &plot);
  for (auto& [method, gs] : lines) {
    const char* c = colors.at(method);
    std::vector<Vec2> pts;
    for (const SummaryGroup* g : gs) {
      const Vec2 p{ax.Of(g->by_values[0]), g->objective_mean.at(metric)};
      const double sd = g->objective_stddev.at(metric);
      pts.push_back(p);
      plot.ErrorBar(p.x, p.y - sd, p.y + sd, c);
      if (g == &groups[best < 0 ? 0 : best] && best >= 0)
        plot.Ring(p, 8, "black", "class=\"best\"");
    }
    plot.Polyline(pts, c, 2);
    for (const Vec2& p : pts) plot.Dot(p, 3, c);
    plot.Legend(method, c);
  }
  plot.Legend("error bars: +-1 sd", "#555");
  if (best >= 0) plot.Legend("ringed: best", "black");
  if (crossed) plot.Legend("x: no successful row", "#888");
  return plot;
}

// Colour of a cell: light yellow (worse) over teal to dark blue (better),
// t in [0, 1] (ColorBrewer YlGnBu's ends and middle).
std::string CellColor(double t) {
  static const double kStops[3][3] = {
      {255, 255, 204}, {65, 182, 196}, {37, 52, 148}};
  const int k = t < 0.5 ? 0 : 1;
  const double u = std::clamp(t < 0.5 ? 2 * t : 2 * t - 1, 0.0, 1.0);
  int c[3];
  for (int i = 0; i < 3; ++i)
    c[i] =
        static_cast<int>(kStops[k][i] + u * (kStops[k + 1][i] - kStops[k][i]));
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

// One heatmap cell: its colour on the scale [lo, hi] of means (grey without
// successful rows), its mean, failed count and data attributes.
void DrawCell(const SummaryGroup& g, const Objective& obj, const Axis& ax,
              const Axis& ay, double lo, double hi, bool is_best,
              SvgPlot* plot) {
  const double x = ax.Of(g.by_values[0]), y = ay.Of(g.by_values[1]);
  const auto m = g.objective_mean.find(obj.metric);
  const bool has = m != g.objective_mean.end();
  double t = has && hi > lo ? (m->second - lo) / (hi - lo) : 1.0;
  if (!obj.maximize) t = 1.0 - t;
  const std::string attrs =
      std::string("class=\"cell") + (is_best ? " best" : "") + "\" data-x=\"" +
      XmlEscape(g.by_values[0]) + "\" data-y=\"" + XmlEscape(g.by_values[1]) +
      "\" data-mean=\"" + (has ? Fmt("%.6g", m->second) : "") +
      "\" data-failed=\"" + std::to_string(g.failed) + "\" stroke=\"white\"";
  plot->Rect(x - 0.5, y - 0.5, x + 0.5, y + 0.5, has ? CellColor(t) : "#d9d9d9",
             attrs);
  const std::string fill =
      has && t > 0.55 ? "fill=\"white\"" : "fill=\"black\"";
  plot->Text({x, y + 0.1},
             (has ? Fmt("%.4g", m->second) : "no successful row") +
                 (is_best ? " *" : ""),
             fill);
  if (g.failed > 0)
    plot->Text(
        {x, y - 0.2},
        std::to_string(g.failed) + "/" + std::to_string(g.count) + " failed",
        fill);
}

std::vector<SvgPlot> Heatmaps(const std::vector<SummaryGroup>& groups,
                              const SummaryOptions& options,
                              const std::string& title) {
  const Objective& obj = options.objectives[0];
  const Axis ax = MakeAxis(groups, 0, true), ay = MakeAxis(groups, 1, true);
  const int best = BestGroup(groups, options.objectives);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::vector<std::string> methods;
  for (const SummaryGroup& g : groups) {
    if (std::find(methods.begin(), methods.end(), g.method) == methods.end())
      methods.push_back(g.method);
    const auto m = g.objective_mean.find(obj.metric);
    if (m != g.objective_mean.end())
      lo = std::min(lo, m->second), hi = std::max(hi, m->second);
  }
  std::vector<SvgPlot> plots;
  for (const std::string& method : methods) {
    SvgPlot::Options o;
    o.width = 760;
    o.height = 120 + 60.0 * ay.values.size();
    // The first heatmap carries the sweep's title.
    o.title = (plots.empty() ? TwoLines(title) + "\n" : std::string()) +
              method + ": " + YLabel(options);
    o.x_label = options.by[0];
    o.y_label = options.by[1];
    o.x_ticks = ax.Ticks();
    o.y_ticks = ay.Ticks();
    SvgPlot plot(o, -0.5, ax.values.size() - 0.5, -0.5, ay.values.size() - 0.5);
    for (size_t i = 0; i < groups.size(); ++i)
      if (groups[i].method == method)
        DrawCell(groups[i], obj, ax, ay, lo, hi, static_cast<int>(i) == best,
                 &plot);
    // The best cell's outline last, over its neighbours' borders.
    if (best >= 0 && groups[best].method == method) {
      const double x = ax.Of(groups[best].by_values[0]);
      const double y = ay.Of(groups[best].by_values[1]);
      plot.Rect(x - 0.5, y - 0.5, x + 0.5, y + 0.5, "none",
                "stroke=\"black\" stroke-width=\"4\"");
    }
    plots.push_back(std::move(plot));
  }
  if (!plots.empty()) {
    SvgPlot& first = plots.front();
    // The colour scale's two ends.
    const bool any = std::isfinite(lo);
    first.LegendBox(
        (any ? Fmt("%.4g", obj.maximize ? hi : lo) : "-") + " (better)",
        CellColor(1));
    first.LegendBox(
        (any ? Fmt("%.4g", obj.maximize ? lo : hi) : "-") + " (worse)",
        CellColor(0));
    first.LegendBox("no successful row", "#d9d9d9");
    if (best >= 0) first.Legend("outlined, *: best", "black");
  }
  return plots;
}

// "0.1/250": a group's setting, its values in --by order.
std::string SettingText(const SummaryGroup& g) {
  std::string t;
  for (size_t k = 0; k < g.by_values.size(); ++k)
    t += (k ? "/" : "") + g.by_values[k];
  return t;
}

// The first two objectives' means of every group, one colour per method
// (grey: more failed rows than the fewest), the Pareto front ringed, joined
// and labelled.
SvgPlot ParetoPlot(const std::vector<SummaryGroup>& groups,
                   const SummaryOptions& options) {
  const Objective &a = options.objectives[0], &b = options.objectives[1];
  const std::vector<int> front = ParetoFront(groups, options.objectives);
  std::vector<int> shown;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0,
         y1 = -x0;
  for (size_t i = 0; i < groups.size(); ++i) {
    const auto& m = groups[i].objective_mean;
    if (!m.count(a.metric) || !m.count(b.metric)) continue;
    shown.push_back(static_cast<int>(i));
    x0 = std::min(x0, m.at(a.metric)), x1 = std::max(x1, m.at(a.metric));
    y0 = std::min(y0, m.at(b.metric)), y1 = std::max(y1, m.at(b.metric));
  }
  SvgPlot::Options o;
  o.width = 760;
  o.height = 420;
  o.title = "Pareto front: " + a.Label() + " against " + b.Label();
  std::string by;
  for (size_t k = 0; k < options.by.size(); ++k)
    by += (k ? "/" : "") + options.by[k];
  o.title += "\nfront labelled method " + by;
  o.x_label = "mean " + a.Label();
  o.y_label = "mean " + b.Label();
  const double mx = 0.1 * (x1 - x0), my = 0.1 * (y1 - y0);
  SvgPlot plot(o, x0 - mx, x1 + mx, y0 - my, y1 + my);
  auto at = [&](int i) {
    const auto& m = groups[i].objective_mean;
    return Vec2{m.at(a.metric), m.at(b.metric)};
  };
  std::vector<Vec2> line;
  for (int i : front) line.push_back(at(i));
  std::sort(line.begin(), line.end(),
            [](const Vec2& p, const Vec2& q) { return p.x < q.x; });
  plot.Polyline(line, "black", 1.2, "5,3");
  std::vector<std::string> methods;
  int labelled = 0;
  for (int i : shown) {
    auto it = std::find(methods.begin(), methods.end(), groups[i].method);
    if (it == methods.end())
      it = methods.insert(methods.end(), groups[i].method);
    const bool on = std::count(front.begin(), front.end(), i) > 0;
    plot.Dot(at(i), 4, SvgPlot::Color(static_cast<int>(it - methods.begin())));
    if (!on) continue;
    plot.Ring(at(i), 8, "black", "class=\"pareto\"");
    // Labels above and below in turn, so that neighbours do not overlap.
    const double dy = (labelled++ % 2 ? -0.06 : 0.05) * (y1 - y0 + 1e-9);
    plot.Text({at(i).x, at(i).y + dy},
              groups[i].method + " " + SettingText(groups[i]),
              "font-size=\"10\"");
  }
  for (size_t k = 0; k < methods.size(); ++k)
    plot.Legend(methods[k], SvgPlot::Color(static_cast<int>(k)));
  plot.Legend("ringed: Pareto front", "black", "5,3");
  return plot;
}

}  // namespace

std::string SummarySvg(const std::vector<SummaryGroup>& groups,
                       const SummaryOptions& options,
                       const std::string& title) {
  std::vector<SvgPlot> plots;
  if (options.by.size() >= 2) {
    plots = Heatmaps(groups, options, title);
  } else {
    plots.push_back(LinePlot(groups, options, title));
  }
  if (options.objectives.size() >= 2)
    plots.push_back(ParetoPlot(groups, options));
  std::vector<const SvgPlot*> ptrs;
  for (const SvgPlot& p : plots) ptrs.push_back(&p);
  return SvgPlot::Document(ptrs);
}

}  // namespace tebvs::app
