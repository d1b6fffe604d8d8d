// sweep-summary: groups, objectives, the best group, table and plots (see
// apps/sweep_summary.h).
#include "apps/sweep_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>
#include <sstream>

#include "core/options.h"
#include "core/strict_json.h"
#include "sim/svg.h"

namespace tebvs::app {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

int ColumnOf(const RowTable& t, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  return it == t.columns.end() ? -1 : static_cast<int>(it - t.columns.begin());
}

// A number field as a double, NaN for an empty or non-numeric field.
double NumberOf(const std::string& field) {
  if (field.empty()) return kNan;
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  return *end == '\0' ? v : kNan;
}

// One spelling per value: "0.30" and "0.3" are the same setting.
std::string Canonical(const std::string& field) {
  const double v = NumberOf(field);
  return std::isnan(v) ? field : FormatNumber(v);
}

std::vector<std::string> SplitAny(const std::string& s, const char* seps) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (std::strchr(seps, c)) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

struct Stats {
  double mean = kNan, sd = kNan, min = kNan;
  int n = 0;
};
Stats StatsOf(const std::vector<double>& v) {
  Stats s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / v.size();
  double var = 0;
  for (double x : v) var += (x - s.mean) * (x - s.mean);
  // Sample standard deviation (n - 1); 0 for a single row.
  s.sd = v.size() > 1 ? std::sqrt(var / (v.size() - 1)) : 0.0;
  s.min = *std::min_element(v.begin(), v.end());
  return s;
}

// Whether a row is successful (see SummaryGroup).
bool RowOk(const RowTable& t, const std::vector<std::string>& row) {
  const int status = ColumnOf(t, "status");
  if (status >= 0 && row[status] == "error") return false;
  for (const char* flag : {"feasible", "reached"}) {
    const int c = ColumnOf(t, flag);
    if (c >= 0 && NumberOf(row[c]) != 1.0) return false;
  }
  return true;
}

// The columns that identify a row's job apart from its key: problem, method,
// seed and the swept parameters (between those and "status").
std::vector<int> IdentityColumns(const RowTable& t) {
  std::vector<int> out;
  const int status = ColumnOf(t, "status");
  for (const char* c : {"problem", "method", "seed"})
    if (ColumnOf(t, c) >= 0) out.push_back(ColumnOf(t, c));
  const int first = std::max(ColumnOf(t, "method"), ColumnOf(t, "seed")) + 1;
  for (int c = first; c > 0 && c < status; ++c) out.push_back(c);
  return out;
}

// Each row's objective values (NaN: not a successful row, or no usable
// baseline), by objective.
StatusOr<std::vector<std::vector<double>>> ObjectiveValues(
    const RowTable& t, const SummaryOptions& o) {
  std::vector<int> metric_cols;
  for (const Objective& obj : o.objectives)
    metric_cols.push_back(ColumnOf(t, obj.metric));
  std::vector<std::vector<double>> out(t.rows.size());
  for (size_t r = 0; r < t.rows.size(); ++r) {
    for (int c : metric_cols)
      out[r].push_back(c >= 0 && RowOk(t, t.rows[r]) ? NumberOf(t.rows[r][c])
                                                     : kNan);
  }
  if (o.baseline.empty()) return out;
  const std::vector<int> id = IdentityColumns(t);
  std::map<int, std::string> fixed;  // column -> baseline value
  for (const auto& [name, value] : o.baseline) {
    const int c = ColumnOf(t, name);
    if (c < 0 || name == "problem" || name == "seed" ||
        std::find(id.begin(), id.end(), c) == id.end())
      return InvalidArgumentError("--baseline: '" + ClipForMessage(name, 60) +
                                  "' is not a swept parameter or method");
    fixed[c] = Canonical(value);
  }
  auto identity = [&](const std::vector<std::string>& row, bool at_base) {
    std::string key;
    for (int c : id)
      key += (at_base && fixed.count(c) ? fixed[c] : Canonical(row[c])) + "|";
    return key;
  };
  std::map<std::string, size_t> base_row;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    bool is_base = true;
    for (const auto& [c, v] : fixed)
      is_base = is_base && Canonical(t.rows[r][c]) == v;
    if (is_base) base_row[identity(t.rows[r], false)] = r;
  }
  if (base_row.empty())
    return InvalidArgumentError("--baseline: no row has that setting");
  std::vector<std::vector<double>> ratio = out;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const auto b = base_row.find(identity(t.rows[r], true));
    for (size_t k = 0; k < metric_cols.size(); ++k) {
      const double base = b == base_row.end() ? kNan : out[b->second][k];
      ratio[r][k] = std::isfinite(base) && base != 0 ? out[r][k] / base : kNan;
    }
  }
  return ratio;
}

using GroupKey = std::pair<std::string, std::vector<std::string>>;

// Groups sorted by method, then by the numeric value of each by-column.
bool GroupLess(const GroupKey& a, const GroupKey& b) {
  if (a.first != b.first) return a.first < b.first;
  for (size_t i = 0; i < a.second.size(); ++i) {
    const double x = std::strtod(a.second[i].c_str(), nullptr);
    const double y = std::strtod(b.second[i].c_str(), nullptr);
    if (x != y) return x < y;
    if (a.second[i] != b.second[i]) return a.second[i] < b.second[i];
  }
  return false;
}

// The metric columns of the table (problem and scenario metrics), in order.
std::vector<std::pair<std::string, int>> MetricColumns(const RowTable& t) {
  std::vector<std::pair<std::string, int>> metrics;
  for (const auto* names : {&MetricNames(), &ScenarioMetricNames()}) {
    for (const std::string& m : *names) {
      const bool seen =
          std::any_of(metrics.begin(), metrics.end(),
                      [&](const auto& x) { return x.first == m; });
      if (ColumnOf(t, m) >= 0 && !seen) metrics.push_back({m, ColumnOf(t, m)});
    }
  }
  return metrics;
}

// A group's values while rows are read.
struct Samples {
  std::map<std::string, std::vector<double>> metric, objective;
  int rows = 0, failed = 0;
};

SummaryGroup GroupOf(const GroupKey& key, const Samples& s) {
  SummaryGroup g;
  g.method = key.first;
  g.by_values = key.second;
  g.count = s.rows;
  g.failed = s.failed;
  for (const auto& [name, v] : s.metric) {
    const Stats st = StatsOf(v);
    g.mean[name] = st.mean, g.stddev[name] = st.sd, g.min[name] = st.min;
  }
  for (const auto& [name, v] : s.objective) {
    const Stats st = StatsOf(v);
    g.objective_count[name] = st.n;
    if (st.n == 0) continue;
    g.objective_mean[name] = st.mean, g.objective_stddev[name] = st.sd;
  }
  return g;
}

// The non-objective columns of the table: a few metrics over all rows.
std::vector<std::string> ShownColumns(const std::vector<SummaryGroup>& groups,
                                      const SummaryOptions& options) {
  const bool scenario = !groups.empty() && groups[0].mean.count("reached");
  const std::vector<std::string> candidates =
      scenario ? std::vector<std::string>{"reached",
                                          "time_s",
                                          "end_position_error_m",
                                          "min_clearance_m",
                                          "plan_ms_mean",
                                          "domega_linear_mean"}
               : std::vector<std::string>{
                     "duration_s",         "solve_time_ms",
                     "feasible",           "min_clearance_m",
                     "violation_velocity", "violation_acceleration"};
  // An objective is shown once.
  std::vector<std::string> shown;
  for (const std::string& c : candidates)
    if (std::none_of(options.objectives.begin(), options.objectives.end(),
                     [&](const Objective& o) { return o.metric == c; }))
      shown.push_back(c);
  return shown;
}

}  // namespace

std::string Objective::Label() const {
  return metric + (maximize ? " (max)" : " (min)");
}

bool LargerIsBetter(const std::string& metric) {
  return metric == "feasible" || metric == "reached" ||
         metric == "min_clearance_m";
}

StatusOr<std::vector<Objective>> ParseObjectives(
    const std::string& text, const std::vector<std::string>& known) {
  std::vector<Objective> out;
  for (const std::string& item : SplitAny(text, ",")) {
    const size_t colon = item.find(':');
    Objective o;
    o.metric = item.substr(0, colon);
    const std::string dir =
        colon == std::string::npos ? "" : item.substr(colon + 1);
    if (std::find(known.begin(), known.end(), o.metric) == known.end())
      return InvalidArgumentError("--metric: unknown metric '" +
                                  ClipForMessage(o.metric, 60) + "'");
    if (colon != std::string::npos && dir != "min" && dir != "max")
      return InvalidArgumentError("--metric: expected " + o.metric +
                                  ":min or " + o.metric + ":max, got '" +
                                  ClipForMessage(item, 60) + "'");
    o.maximize = dir.empty() ? LargerIsBetter(o.metric) : dir == "max";
    for (const Objective& prev : out)
      if (prev.metric == o.metric)
        return InvalidArgumentError("--metric: '" + o.metric +
                                    "' listed twice");
    out.push_back(o);
  }
  return out;
}

StatusOr<std::map<std::string, std::string>> ParseBaseline(
    const std::string& text) {
  std::map<std::string, std::string> out;
  for (const std::string& item : SplitAny(text, ";,")) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      return InvalidArgumentError(
          "--baseline: expected name=value[;name=value], got '" +
          ClipForMessage(item, 60) + "'");
    if (!out.emplace(item.substr(0, eq), item.substr(eq + 1)).second)
      return InvalidArgumentError("--baseline: '" + item.substr(0, eq) +
                                  "' given twice");
  }
  return out;
}

StatusOr<std::vector<SummaryGroup>> Summarize(
    const RowTable& table, const std::vector<std::string>& by) {
  return Summarize(table, SummaryOptions{by, {}, {}});
}

StatusOr<std::vector<SummaryGroup>> Summarize(const RowTable& table,
                                              const SummaryOptions& options) {
  const int method_col = ColumnOf(table, "method");
  if (method_col < 0) return InvalidArgumentError("no 'method' column");
  std::vector<int> by_cols;
  for (const std::string& b : options.by) {
    const int c = ColumnOf(table, b);
    if (c < 0)
      return InvalidArgumentError("--by: no column '" + ClipForMessage(b, 60) +
                                  "'");
    by_cols.push_back(c);
  }
  StatusOr<std::vector<std::vector<double>>> objective =
      ObjectiveValues(table, options);
  if (!objective.ok()) return objective.status();
  const auto metrics = MetricColumns(table);
  std::map<GroupKey, Samples> samples;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    GroupKey key{row[method_col], {}};
    for (int c : by_cols) key.second.push_back(row[c]);
    Samples& s = samples[key];
    ++s.rows;
    s.failed += RowOk(table, row) ? 0 : 1;
    for (const auto& [name, c] : metrics)
      if (std::isfinite(NumberOf(row[c])))
        s.metric[name].push_back(NumberOf(row[c]));
    for (size_t k = 0; k < options.objectives.size(); ++k) {
      auto& v = s.objective[options.objectives[k].metric];
      if (std::isfinite((*objective)[r][k])) v.push_back((*objective)[r][k]);
    }
  }
  std::vector<GroupKey> order;
  for (const auto& [key, s] : samples) order.push_back(key);
  std::sort(order.begin(), order.end(), GroupLess);
  std::vector<SummaryGroup> out;
  for (const GroupKey& key : order) out.push_back(GroupOf(key, samples[key]));
  return out;
}

int BestGroup(const std::vector<SummaryGroup>& groups,
              const std::vector<Objective>& objectives) {
  if (objectives.empty()) return -1;
  // a better than b: lower failure share, then each objective in turn.
  auto better = [&](const SummaryGroup& a, const SummaryGroup& b) {
    const double fa = a.count ? double(a.failed) / a.count : 1.0;
    const double fb = b.count ? double(b.failed) / b.count : 1.0;
    if (fa != fb) return fa < fb;
    for (const Objective& o : objectives) {
      const auto x = a.objective_mean.find(o.metric);
      const auto y = b.objective_mean.find(o.metric);
      if (x == a.objective_mean.end() || y == b.objective_mean.end())
        return x != a.objective_mean.end();
      if (x->second != y->second)
        return o.maximize ? x->second > y->second : x->second < y->second;
    }
    return false;
  };
  int best = -1;
  for (size_t i = 0; i < groups.size(); ++i) {
    if (!groups[i].objective_mean.count(objectives[0].metric)) continue;
    if (best < 0 || better(groups[i], groups[best])) best = static_cast<int>(i);
  }
  return best;
}

namespace {
double FailedShare(const SummaryGroup& g) {
  return g.count ? static_cast<double>(g.failed) / g.count : 1.0;
}
}  // namespace

std::vector<int> ParetoFront(const std::vector<SummaryGroup>& groups,
                             const std::vector<Objective>& objectives) {
  if (objectives.size() < 2) return {};
  const Objective &a = objectives[0], &b = objectives[1];
  // The candidates: a value of both objectives and the lowest failed share.
  std::vector<int> cand;
  double share = 2.0;
  for (size_t i = 0; i < groups.size(); ++i) {
    const SummaryGroup& g = groups[i];
    if (!g.objective_mean.count(a.metric) || !g.objective_mean.count(b.metric))
      continue;
    if (FailedShare(g) < share) cand.clear(), share = FailedShare(g);
    if (FailedShare(g) == share) cand.push_back(static_cast<int>(i));
  }
  // Larger-is-better values of group i.
  auto value = [&](int i, const Objective& o) {
    const double v = groups[i].objective_mean.at(o.metric);
    return o.maximize ? v : -v;
  };
  std::vector<int> front;
  for (int i : cand) {
    const bool dominated = std::any_of(cand.begin(), cand.end(), [&](int j) {
      return value(j, a) >= value(i, a) && value(j, b) >= value(i, b) &&
             (value(j, a) > value(i, a) || value(j, b) > value(i, b));
    });
    if (!dominated) front.push_back(i);
  }
  return front;
}

std::string SummaryTitle(const RowTable& table, const SummaryOptions& options,
                         const std::vector<SummaryGroup>& groups) {
  std::string t;
  for (size_t i = 0; i < options.objectives.size(); ++i)
    t += (i ? ", " : "") + options.objectives[i].Label();
  if (!options.baseline.empty()) t += " relative to";
  for (const auto& [name, value] : options.baseline)
    t += " " + name + "=" + value;
  t += " by ";
  for (size_t i = 0; i < options.by.size(); ++i)
    t += (i ? " x " : "") + options.by[i];
  auto distinct = [&](const char* column) {
    std::set<std::string> v;
    const int c = ColumnOf(table, column);
    for (const auto& row : table.rows)
      if (c >= 0) v.insert(row[c]);
    return v.size();
  };
  int failed = 0;
  for (const SummaryGroup& g : groups) failed += g.failed;
  auto count = [](size_t n, const std::string& what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s") + ", ";
  };
  t += ": " + count(distinct("problem"), "problem") +
       count(distinct("method"), "method");
  if (ColumnOf(table, "seed") >= 0) t += count(distinct("seed"), "seed");
  return t + std::to_string(table.rows.size()) + " rows (" +
         std::to_string(failed) + " failed)";
}

namespace {

// What the table shows besides method, settings, rows and failed.
struct TableLayout {
  std::vector<std::string> shown;  // other metrics
  bool clearance = false;          // the smallest min_clearance_m
  bool pareto = false;             // two or more objectives
  std::string ratio;               // " / baseline" with --baseline
};

std::string MeanCell(const std::map<std::string, double>& mean,
                     const std::map<std::string, double>& sd,
                     const std::string& m) {
  const auto it = mean.find(m);
  return it == mean.end()
             ? std::string(" - |")
             : Fmt(" %.4g", it->second) + Fmt(" (%.2g) |", sd.at(m));
}

std::string TableHeader(const SummaryOptions& options, const TableLayout& l) {
  std::ostringstream o;
  o << "| method |";
  for (const std::string& b : options.by) o << " " << b << " |";
  o << " rows | failed |";
  for (const Objective& obj : options.objectives)
    o << " " << obj.metric << l.ratio << (obj.maximize ? " (max)" : " (min)")
      << " mean (sd) |";
  for (const std::string& c : l.shown) o << " " << c << " mean (sd) |";
  if (l.clearance) o << " min_clearance_m min |";
  if (l.pareto) o << " pareto |";
  o << "\n|---|";
  for (size_t i = 0; i < options.by.size() + 2 + options.objectives.size() +
                             l.shown.size() + l.clearance + l.pareto;
       ++i)
    o << "---|";
  return o.str() + "\n";
}

std::string TableRow(const SummaryGroup& g, const SummaryOptions& options,
                     const TableLayout& l, bool best, bool on_front) {
  std::ostringstream o;
  o << "| " << g.method << (best ? " *" : "") << " |";
  for (const std::string& v : g.by_values) o << " " << v << " |";
  o << " " << g.count << " | " << g.failed << " |";
  for (const Objective& obj : options.objectives)
    o << MeanCell(g.objective_mean, g.objective_stddev, obj.metric);
  for (const std::string& c : l.shown) o << MeanCell(g.mean, g.stddev, c);
  if (l.clearance) {
    const auto m = g.min.find("min_clearance_m");
    o << (m == g.min.end() ? std::string(" - |") : Fmt(" %.4g |", m->second));
  }
  if (l.pareto) o << (on_front ? " yes |" : " |");
  return o.str() + "\n";
}

}  // namespace

std::string SummaryTable(const std::vector<SummaryGroup>& groups,
                         const SummaryOptions& options,
                         const std::string& title) {
  const bool scenario = !groups.empty() && groups[0].mean.count("reached");
  TableLayout l;
  l.shown = ShownColumns(groups, options);
  l.clearance = std::any_of(groups.begin(), groups.end(), [](const auto& g) {
    return g.min.count("min_clearance_m") > 0;
  });
  l.pareto = options.objectives.size() >= 2;
  l.ratio = options.baseline.empty() ? "" : " / baseline";
  const int best = BestGroup(groups, options.objectives);
  const std::vector<int> front = ParetoFront(groups, options.objectives);
  std::ostringstream o;
  o << "## " << title << "\n\n" << TableHeader(options, l);
  for (size_t i = 0; i < groups.size(); ++i) {
    const int k = static_cast<int>(i);
    o << TableRow(groups[i], options, l, k == best,
                  std::count(front.begin(), front.end(), k) > 0);
  }
  o << "\nObjectives over the successful rows ("
    << (scenario ? "reached" : "feasible") << " = 1, status not error)"
    << (l.ratio.empty() ? "" : ", each divided by its problem's baseline row")
    << "; other columns over all rows.\n";
  if (best >= 0)
    o << "* best: the fewest failed rows, then the "
      << (options.objectives[0].maximize ? "highest" : "lowest") << " mean "
      << options.objectives[0].metric << l.ratio << "\n";
  if (l.pareto)
    o << "pareto: no group with as few failed rows is as good in both "
      << options.objectives[0].Label() << " and "
      << options.objectives[1].Label() << " and better in one\n";
  return o.str();
}

bool GeometricValues(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  if (v.size() < 2 || v.front() <= 0 || v.back() < 10 * v.front()) return false;
  if (v.size() == 2) return true;
  // Coefficient of variation of the steps, linear and log.
  auto cv = [&](bool log) {
    std::vector<double> d;
    for (size_t i = 1; i < v.size(); ++i)
      d.push_back(log ? std::log(v[i] / v[i - 1]) : v[i] - v[i - 1]);
    const Stats s = StatsOf(d);
    return s.sd / s.mean;
  };
  return cv(true) < cv(false);
}

}  // namespace tebvs::app
