// Parameter sweeps: parsing, job lists, rows, summaries (see apps/sweep.h).
#include "apps/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "core/families.h"
#include "core/file_io.h"
#include "core/strict_json.h"

namespace tebvs::app {
namespace {

constexpr int kMaxValuesPerAxis = 100000;

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

// A number, or true / false for booleans.
bool ParseValue(const ParamInfo& p, const std::string& text, double* out) {
  const std::string t = Trim(text);
  if (p.type == ParamType::kBool) {
    if (t == "true" || t == "1") return *out = 1.0, true;
    if (t == "false" || t == "0") return *out = 0.0, true;
    return false;
  }
  if (t.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || !std::isfinite(v)) return false;
  if (p.type == ParamType::kInt && v != std::floor(v)) return false;
  *out = v;
  return true;
}

Status CheckInRange(const ParamInfo& p, double v, const std::string& where) {
  PlannerConfig scratch;
  return SetParameter(p, v, where, &scratch);
}

std::string ValueText(const ParamInfo& p, double v) {
  if (p.type == ParamType::kBool) return v != 0 ? "true" : "false";
  return FormatNumber(v);
}

std::string Num(double v) {
  if (!std::isfinite(v)) return "";
  return FormatNumber(v);
}

// The columns every row starts with, before the swept parameters.
struct JobColumn {
  const char* name;
  bool scenario_only;
  std::string (*value)(const SweepJob& job, const std::vector<SweepAxis>& axes);
};
const JobColumn kJobColumns[] = {
    {"job", false,
     [](const SweepJob& j, const std::vector<SweepAxis>&) {
       return std::to_string(j.index);
     }},
    {"key", false,
     [](const SweepJob& j, const std::vector<SweepAxis>& axes) {
       return j.Key(axes);
     }},
    {"problem", false,
     [](const SweepJob& j, const std::vector<SweepAxis>&) {
       return j.problem;
     }},
    {"method", false,
     [](const SweepJob& j, const std::vector<SweepAxis>&) { return j.method; }},
    {"seed", true, [](const SweepJob& j, const std::vector<SweepAxis>&) {
       return std::to_string(j.seed);
     }}};

// A metric column: its name and its value (NaN: an empty field).
template <typename Metrics>
struct MetricColumn {
  std::string name;
  std::function<double(const Metrics& m)> value;
};

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The metrics of a problem's plan: its figures, then one column per reported
// violation (core/families.h: a family added there gets its column here).
std::vector<MetricColumn<Result>> MakePlanMetrics() {
  std::vector<MetricColumn<Result>> columns = {
      {"feasible", [](const Result& r) { return r.feasible ? 1.0 : 0.0; }},
      {"duration_s", [](const Result& r) { return r.duration; }},
      {"poses",
       [](const Result& r) { return static_cast<double>(r.stats.poses); }},
      {"solve_time_ms", [](const Result& r) { return r.stats.solve_time_ms; }},
      {"ceres_iterations",
       [](const Result& r) {
         return static_cast<double>(r.stats.ceres_iterations);
       }},
      {"admm_iterations",
       [](const Result& r) {
         return static_cast<double>(r.stats.admm_iterations);
       }},
      {"min_clearance_m",
       [](const Result& r) { return r.min_clearance.value_or(kNan); }}};
  std::vector<std::string> names;
  for (const auto& [name, value] : NamedViolations(Violations())) {
    // The sweep's clearance column is the band's, between poses included.
    if (name != "clearance_at_poses") names.push_back(name);
  }
  for (const std::string& name : ExtraViolationNames()) names.push_back(name);
  for (const std::string& name : names) {
    columns.push_back({"violation_" + name, [name](const Result& r) {
                         for (const auto& [n, v] :
                              NamedViolations(r.violations))
                           if (n == name) return v;
                         return 0.0;
                       }});
  }
  return columns;
}

const std::vector<MetricColumn<Result>>& PlanMetrics() {
  static const std::vector<MetricColumn<Result>> columns = MakePlanMetrics();
  return columns;
}

// The metrics of a scenario's closed-loop run.
const std::vector<MetricColumn<RunMetrics>> kRunMetrics = {
    {"reached", [](const RunMetrics& m) { return m.reached ? 1.0 : 0.0; }},
    {"time_s", [](const RunMetrics& m) { return m.time; }},
    {"end_position_error_m",
     [](const RunMetrics& m) { return m.end_position_error; }},
    {"end_heading_error_rad",
     [](const RunMetrics& m) { return m.end_heading_error; }},
    {"path_length_m", [](const RunMetrics& m) { return m.path_length; }},
    {"min_clearance_m",
     [](const RunMetrics& m) { return m.min_clearance.value_or(kNan); }},
    {"collisions",
     [](const RunMetrics& m) { return static_cast<double>(m.collisions); }},
    {"failed_plans",
     [](const RunMetrics& m) { return static_cast<double>(m.failed_plans); }},
    {"cycles",
     [](const RunMetrics& m) { return static_cast<double>(m.cycles); }},
    {"plan_ms_mean", [](const RunMetrics& m) { return m.plan_ms.mean; }},
    {"plan_ms_p95", [](const RunMetrics& m) { return m.plan_ms.p95; }},
    {"plan_ms_max", [](const RunMetrics& m) { return m.plan_ms.max; }},
    {"domega_rotation_mean",
     [](const RunMetrics& m) { return m.variation[kDomegaRotation].mean; }},
    {"dv_rotation_mean",
     [](const RunMetrics& m) { return m.variation[kDvRotation].mean; }},
    {"domega_linear_mean",
     [](const RunMetrics& m) { return m.variation[kDomegaLinear].mean; }},
    {"domega_linear_std",
     [](const RunMetrics& m) { return m.variation[kDomegaLinear].stddev; }},
    {"dv_linear_mean",
     [](const RunMetrics& m) { return m.variation[kDvLinear].mean; }},
    {"dv_linear_std",
     [](const RunMetrics& m) { return m.variation[kDvLinear].stddev; }}};

template <typename Metrics>
std::vector<std::string> NamesOf(
    const std::vector<MetricColumn<Metrics>>& columns) {
  std::vector<std::string> names;
  for (const MetricColumn<Metrics>& c : columns) names.push_back(c.name);
  return names;
}

// A row in RowColumns() order: the job's columns, its point, `status`, then
// each metric of `m` (empty fields for none).
template <typename Metrics>
std::vector<std::string> Row(const SweepJob& job,
                             const std::vector<SweepAxis>& axes, bool scenario,
                             const std::string& status,
                             const std::vector<MetricColumn<Metrics>>& metrics,
                             const Metrics* m) {
  std::vector<std::string> v;
  for (const JobColumn& j : kJobColumns)
    if (scenario || !j.scenario_only) v.push_back(j.value(job, axes));
  for (size_t i = 0; i < axes.size(); ++i)
    v.push_back(ValueText(*axes[i].param, job.values[i]));
  v.push_back(status);
  for (const MetricColumn<Metrics>& c : metrics)
    v.push_back(m ? Num(c.value(*m)) : std::string());
  return v;
}

// Name options are not axes (docs/sweeps.md, "The space"): the method has its
// own (--methods), a kinematics or split changes which other options apply,
// and a sweep's values are numbers.
Status ChoiceAxisError(const ChoiceInfo& c) {
  const std::string name = c.name;
  return InvalidArgumentError(
      "--grid: '" + name + "' is a name option (" + c.RangeText() +
      "), not a sweep axis: " +
      (name == "method" ? "use --methods"
                        : "set it in the problem files, one sweep per value "
                          "(docs/sweeps.md)"));
}

}  // namespace

StatusOr<std::vector<SweepAxis>> ParseGrid(const std::string& text,
                                           bool random) {
  std::vector<SweepAxis> axes;
  if (Trim(text).empty()) return axes;
  std::set<std::string> seen;
  for (const std::string& raw : Split(text, ';')) {
    const std::string item = Trim(raw);
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    const std::string name = Trim(item.substr(0, eq));
    const ParamInfo* p = FindParameter(name);
    if (p == nullptr && FindChoice(name) != nullptr)
      return ChoiceAxisError(*FindChoice(name));
    if (p == nullptr)
      return InvalidArgumentError("--grid: unknown parameter '" + name +
                                  "' (see tebvs params)");
    if (!seen.insert(name).second)
      return InvalidArgumentError("--grid: '" + name + "' given twice");
    SweepAxis axis;
    axis.param = p;
    const std::string where = "--grid: " + name;
    if (random) {
      axis.random = true;
      if (eq == std::string::npos) {
        if (p->type == ParamType::kBool) {
          axis.lo = 0, axis.hi = 1;
        } else if (!std::isfinite(p->min) || !std::isfinite(p->max) ||
                   p->max >= kParameterMagnitudeLimit) {
          return InvalidArgumentError(
              where + ": its declared range (" + p->RangeText() +
              ") is unbounded; give one as " + name + "=lo:hi");
        } else {
          axis.lo = p->min, axis.hi = p->max;
        }
      } else {
        const std::vector<std::string> b = Split(item.substr(eq + 1), ':');
        if (b.size() != 2 || !ParseValue(*p, b[0], &axis.lo) ||
            !ParseValue(*p, b[1], &axis.hi) || axis.hi < axis.lo) {
          return InvalidArgumentError(where +
                                      ": expected lo:hi with lo <= hi, got '" +
                                      item.substr(eq + 1) + "'");
        }
        for (double v : {axis.lo, axis.hi}) {
          if (Status s = CheckInRange(*p, v, where); !s.ok()) return s;
        }
      }
      axes.push_back(axis);
      continue;
    }
    if (eq == std::string::npos || Trim(item.substr(eq + 1)).empty())
      return InvalidArgumentError(where +
                                  ": expected name=v1,v2,... or "
                                  "name=start:step:end");
    for (const std::string& part : Split(item.substr(eq + 1), ',')) {
      const std::vector<std::string> r = Split(part, ':');
      if (r.size() == 1) {
        double v = 0;
        if (!ParseValue(*p, r[0], &v))
          return InvalidArgumentError(
              where + ": expected " +
              (p->type == ParamType::kBool  ? std::string("true or false")
               : p->type == ParamType::kInt ? "an integer"
                                            : "a number") +
              ", got '" + Trim(r[0]) + "'");
        axis.values.push_back(v);
      } else if (r.size() == 3 && p->type != ParamType::kBool) {
        double a = 0, step = 0, b = 0;
        if (!ParseValue(*p, r[0], &a) || !ParseValue(*p, r[1], &step) ||
            !ParseValue(*p, r[2], &b) || step <= 0 || b < a) {
          return InvalidArgumentError(
              where +
              ": expected start:step:end with step > 0 and end >= "
              "start, got '" +
              Trim(part) + "'");
        }
        const double n = std::floor((b - a) / step + 1e-9);
        if (n + 1 > kMaxValuesPerAxis)
          return InvalidArgumentError(where + ": more than " +
                                      std::to_string(kMaxValuesPerAxis) +
                                      " values");
        for (int k = 0; k <= static_cast<int>(n); ++k) {
          // Computed from the start, not accumulated: 0.1:0.1:0.5 ends at 0.5.
          double v = a + k * step;
          v = std::round(v * 1e12) / 1e12;
          axis.values.push_back(v);
        }
      } else {
        return InvalidArgumentError(
            where + ": expected a value or start:step:end, got '" + Trim(part) +
            "'");
      }
    }
    for (double v : axis.values) {
      if (Status s = CheckInRange(*p, v, where); !s.ok()) return s;
    }
    axes.push_back(axis);
  }
  return axes;
}

Status CheckSpaceSize(const std::vector<SweepAxis>& axes, int samples) {
  double points = 1;
  for (const SweepAxis& a : axes)
    if (!a.random) points *= static_cast<double>(a.values.size());
  if (!axes.empty() && axes[0].random) points = samples;
  if (points > kMaxSweepPoints) {
    return InvalidArgumentError("--grid: " + FormatNumber(points) +
                                " points; at most " +
                                FormatNumber(kMaxSweepPoints) + " per sweep");
  }
  return Status::Ok();
}

std::vector<std::vector<double>> SweepPoints(const std::vector<SweepAxis>& axes,
                                             int samples, uint64_t seed) {
  std::vector<std::vector<double>> points;
  const bool random =
      !axes.empty() && std::all_of(axes.begin(), axes.end(),
                                   [](const SweepAxis& a) { return a.random; });
  if (random) {
    std::mt19937_64 rng(seed);
    for (int i = 0; i < samples; ++i) {
      std::vector<double> pt;
      for (const SweepAxis& a : axes) {
        // Uniform in [0, 1) from 53 bits: the same on every standard library.
        const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
        double v = a.lo + u * (a.hi - a.lo);
        if (a.param->type == ParamType::kInt) {
          v = std::floor(a.lo + u * (a.hi - a.lo + 1));
          v = std::min(v, a.hi);
        }
        if (a.param->type == ParamType::kBool) v = u < 0.5 ? 0.0 : 1.0;
        // A sampled exclusive bound (u == 0) is nudged inside.
        if (a.param->min_exclusive && v <= a.param->min)
          v = std::nextafter(a.param->min, a.hi);
        pt.push_back(v);
      }
      points.push_back(pt);
    }
    return points;
  }
  points.push_back({});
  for (const SweepAxis& a : axes) {
    std::vector<std::vector<double>> next;
    for (const auto& pt : points) {
      for (double v : a.values) {
        next.push_back(pt);
        next.back().push_back(v);
      }
    }
    points = std::move(next);
  }
  return points;
}

std::string SweepJob::Key(const std::vector<SweepAxis>& axes) const {
  std::string k = problem + "|" + method + "|";
  if (seed >= 0) k += "seed=" + std::to_string(seed) + "|";
  for (size_t i = 0; i < axes.size(); ++i) {
    if (i) k += ";";
    k += std::string(axes[i].param->name) + "=" +
         ValueText(*axes[i].param, values[i]);
  }
  return k;
}

std::vector<SweepJob> MakeJobs(const std::vector<std::string>& problems,
                               const std::vector<std::string>& methods,
                               const std::vector<std::vector<double>>& points,
                               const std::vector<int64_t>& base_seeds,
                               int seeds) {
  std::vector<SweepJob> jobs;
  const bool scenarios = !base_seeds.empty();
  for (const auto& pt : points) {
    for (size_t i = 0; i < problems.size(); ++i) {
      for (const std::string& m : methods) {
        for (int k = 0; k < (scenarios ? seeds : 1); ++k) {
          SweepJob j;
          j.index = static_cast<int>(jobs.size());
          j.problem = problems[i];
          j.method = m;
          j.seed = scenarios ? base_seeds[i] + k : -1;
          j.values = pt;
          jobs.push_back(std::move(j));
        }
      }
    }
  }
  return jobs;
}

StatusOr<Shard> ParseShard(const std::string& text) {
  Shard s;
  if (text.empty()) return s;
  const std::vector<std::string> p = Split(text, '/');
  char* e1 = nullptr;
  char* e2 = nullptr;
  if (p.size() == 2 && !p[0].empty() && !p[1].empty()) {
    const long i = std::strtol(p[0].c_str(), &e1, 10);
    const long n = std::strtol(p[1].c_str(), &e2, 10);
    if (*e1 == '\0' && *e2 == '\0' && n >= 1 && n <= 1000000 && i >= 0 &&
        i < n) {
      s.index = static_cast<int>(i);
      s.count = static_cast<int>(n);
      return s;
    }
  }
  return InvalidArgumentError("--shard: expected i/n with 0 <= i < n, got '" +
                              text + "'");
}

std::vector<SweepJob> SelectShard(const std::vector<SweepJob>& jobs, Shard s) {
  std::vector<SweepJob> out;
  for (const SweepJob& j : jobs)
    if (j.index % s.count == s.index) out.push_back(j);
  return out;
}

Status ApplyPoint(const std::vector<SweepAxis>& axes,
                  const std::vector<double>& values, PlannerConfig* config) {
  for (size_t i = 0; i < axes.size(); ++i) {
    Status s =
        SetParameter(*axes[i].param, values[i],
                     std::string("--grid: ") + axes[i].param->name, config);
    if (!s.ok()) return s;
  }
  return ValidateConfig(*config);
}

const std::vector<std::string>& MetricNames() {
  static const std::vector<std::string> names = NamesOf(PlanMetrics());
  return names;
}

const std::vector<std::string>& ScenarioMetricNames() {
  static const std::vector<std::string> names = NamesOf(kRunMetrics);
  return names;
}

std::vector<std::string> RowColumns(const std::vector<SweepAxis>& axes,
                                    bool scenario) {
  std::vector<std::string> c;
  for (const JobColumn& j : kJobColumns)
    if (scenario || !j.scenario_only) c.push_back(j.name);
  for (const SweepAxis& a : axes) c.push_back(a.param->name);
  c.push_back("status");
  for (const std::string& m : scenario ? ScenarioMetricNames() : MetricNames())
    c.push_back(m);
  return c;
}

std::vector<std::string> RowValues(const SweepJob& job,
                                   const std::vector<SweepAxis>& axes,
                                   const Result& r) {
  return Row(job, axes, false, PlanStatusName(r.status), PlanMetrics(), &r);
}

std::vector<std::string> ScenarioRowValues(const SweepJob& job,
                                           const std::vector<SweepAxis>& axes,
                                           const RunMetrics& m) {
  return Row(job, axes, true, OutcomeName(m.outcome), kRunMetrics, &m);
}

std::vector<std::string> ErrorRowValues(const SweepJob& job,
                                        const std::vector<SweepAxis>& axes,
                                        bool scenario) {
  if (scenario)
    return Row<RunMetrics>(job, axes, true, "error", kRunMetrics, nullptr);
  const Result none;
  return Row(job, axes, false, "error", PlanMetrics(), &none);
}

std::string CsvLine(const std::vector<std::string>& fields) {
  std::string out;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    const std::string& f = fields[i];
    if (f.find_first_of(",\"\n\r") == std::string::npos) {
      out += f;
      continue;
    }
    out += '"';
    for (char c : f) {
      if (c == '"') out += '"';
      out += c;
    }
    out += '"';
  }
  return out;
}

StatusOr<std::vector<std::string>> ParseCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false, was_quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        cur += c;
      }
    } else if (c == '"' && cur.empty() && !was_quoted) {
      quoted = was_quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
      was_quoted = false;
    } else if (was_quoted) {
      return InvalidArgumentError("text after a closing quote");
    } else {
      cur += c;
    }
  }
  if (quoted) return InvalidArgumentError("unterminated quote");
  out.push_back(cur);
  return out;
}

std::string JsonLine(const std::vector<std::string>& columns,
                     const std::vector<std::string>& values) {
  nlohmann::ordered_json j;
  for (size_t i = 0; i < columns.size(); ++i) j[columns[i]] = values[i];
  return j.dump();
}

StatusOr<RowTable> ReadRows(const std::string& path) {
  StatusOr<std::string> text = ReadFileLimited(path, kMaxRowsFileBytes);
  if (!text.ok()) return text.status();
  const bool jsonl =
      path.size() >= 6 && path.substr(path.size() - 6) == ".jsonl";
  StatusOr<RowTable> t = ParseRows(*text, jsonl);
  if (!t.ok())
    return Status(t.status().code(), path + ": " + t.status().message());
  return t;
}

StatusOr<RowTable> ParseRows(const std::string& text, bool jsonl) {
  RowTable t;
  size_t start = 0;
  int line_no = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // cut off by an interrupted run
    std::string line = text.substr(start, end - start);
    start = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = "line " + std::to_string(line_no) + ": ";
    if (jsonl) {
      nlohmann::ordered_json j;
      if (Status s = ParseStrictJson(line, &j); !s.ok())
        return InvalidArgumentError(where + s.message());
      // An empty object has no columns to compare the next lines with (it made
      // rows of no values that the readers indexed: found by fuzz_sweep_rows).
      if (!j.is_object() || j.empty())
        return InvalidArgumentError(
            where + "expected a JSON object of the row's columns");
      std::vector<std::string> cols, vals;
      for (auto it = j.begin(); it != j.end(); ++it) {
        cols.push_back(it.key());
        vals.push_back(it->is_string() ? it->get<std::string>() : it->dump());
      }
      if (t.columns.empty()) t.columns = cols;
      if (cols != t.columns)
        return InvalidArgumentError(where + "other columns than line 1");
      t.rows.push_back(std::move(vals));
      continue;
    }
    StatusOr<std::vector<std::string>> f = ParseCsvLine(line);
    if (!f.ok()) return InvalidArgumentError(where + f.status().message());
    if (t.columns.empty()) {
      t.columns = *f;
      continue;
    }
    if (f->size() != t.columns.size())
      return InvalidArgumentError(where + "expected " +
                                  std::to_string(t.columns.size()) +
                                  " fields, got " + std::to_string(f->size()));
    t.rows.push_back(std::move(f).value());
  }
  return t;
}

}  // namespace tebvs::app
