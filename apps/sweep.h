// Parameter sweeps (`tebvs sweep`, `tebvs sweep-summary`): the parameter space
// (grids, ranges, seeded random samples over declared ranges), the job list
// and its shards, the rows written per job, and the summary of rows. Pure
// logic: the threads, files and progress live in apps/sweep_command.cc.
#ifndef TEBVS_APPS_SWEEP_H_
#define TEBVS_APPS_SWEEP_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/parameters.h"
#include "core/problem.h"
#include "core/result.h"
#include "core/status.h"
#include "sim/simulator.h"

namespace tebvs::app {

// One swept parameter. Grid axes list their values; random axes give the
// interval [lo, hi] to sample from (ints rounded, bools 0 / 1).
struct SweepAxis {
  const ParamInfo* param = nullptr;
  std::vector<double> values;  // grid
  bool random = false;
  double lo = 0.0, hi = 0.0;  // random
};

// Parses "name=v1,v2;name=start:step:end;..." (--grid). With `random`, every
// axis is "name=lo:hi" or just "name" (the parameter's declared range, which
// must be finite). Every value is checked against the parameter's range here,
// before any job runs. Messages start with "--grid: ".
StatusOr<std::vector<SweepAxis>> ParseGrid(const std::string& text,
                                           bool random);

// The points of the space, one value per axis in axis order: the Cartesian
// product of grid axes (first axis slowest), or `samples` uniform samples of
// random axes from a std::mt19937_64 seeded with `seed` (the same points on
// every machine). Empty axes: one point with no values.
// The largest space a sweep expands: more points are refused before any is
// made (a grid of three fine ranges would otherwise exhaust memory).
constexpr double kMaxSweepPoints = 1e6;
// OK when SweepPoints(axes, samples, ...) has at most kMaxSweepPoints points.
Status CheckSpaceSize(const std::vector<SweepAxis>& axes, int samples);

std::vector<std::vector<double>> SweepPoints(const std::vector<SweepAxis>& axes,
                                             int samples, uint64_t seed);

struct SweepJob {
  int index = 0;               // position in the whole (unsharded) job list
  std::string problem;         // the input file: a problem or a scenario
  std::string method;          // teb, teb_vs; scenarios also dwa
  int64_t seed = -1;           // scenarios: the simulation seed; problems: -1
  std::vector<double> values;  // one per axis
  // "problem|method|name=value;..." (problems) or
  // "scenario|planner|seed=K|name=value;..." (scenarios): what identifies a
  // job in an output file.
  std::string Key(const std::vector<SweepAxis>& axes) const;
};

// Jobs in a fixed order: points, then problems (as given), then methods, then
// seeds. `base_seeds` (scenarios only, one per problem): job seeds are
// base_seeds[i] .. base_seeds[i] + seeds - 1; empty for problems.
std::vector<SweepJob> MakeJobs(const std::vector<std::string>& problems,
                               const std::vector<std::string>& methods,
                               const std::vector<std::vector<double>>& points,
                               const std::vector<int64_t>& base_seeds = {},
                               int seeds = 1);

// "--shard=i/n" with 0 <= i < n: the jobs whose index % n == i. Every job is in
// exactly one of the n shards.
struct Shard {
  int index = 0, count = 1;
};
StatusOr<Shard> ParseShard(const std::string& text);
std::vector<SweepJob> SelectShard(const std::vector<SweepJob>& jobs, Shard s);

// Applies a point to a problem's configuration (range-checked, then the
// cross-field rules). Messages name the parameter.
Status ApplyPoint(const std::vector<SweepAxis>& axes,
                  const std::vector<double>& values, PlannerConfig* config);

// One output row: column names and values as text, in a fixed order: job, key,
// problem, method, [seed,] the swept parameters, status, then every metric.
// Scenario rows have the seed column, the run's outcome as status and the
// closed-loop metrics (ScenarioMetricNames()). Names and values come from one
// table per kind of column (apps/sweep.cc).
std::vector<std::string> RowColumns(const std::vector<SweepAxis>& axes,
                                    bool scenario = false);
std::vector<std::string> RowValues(const SweepJob& job,
                                   const std::vector<SweepAxis>& axes,
                                   const Result& result);
std::vector<std::string> ScenarioRowValues(const SweepJob& job,
                                           const std::vector<SweepAxis>& axes,
                                           const RunMetrics& metrics);
// The row of a job whose point or plan (or run) failed: status "error"; a
// problem's metrics are those of an empty Result, a scenario's are empty.
std::vector<std::string> ErrorRowValues(const SweepJob& job,
                                        const std::vector<SweepAxis>& axes,
                                        bool scenario);
// The metric columns of a row (numbers), as sweep-summary reads them: of a
// problem's plan, and of a scenario's closed-loop run.
const std::vector<std::string>& MetricNames();
const std::vector<std::string>& ScenarioMetricNames();

// CSV (RFC 4180 quoting where needed) and JSON Lines, one row per line.
std::string CsvLine(const std::vector<std::string>& fields);
StatusOr<std::vector<std::string>> ParseCsvLine(const std::string& line);
std::string JsonLine(const std::vector<std::string>& columns,
                     const std::vector<std::string>& values);

// A table of rows read back (CSV with a header line, or JSON Lines).
struct RowTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};
// Reads a sweep output file; complete lines only (a line cut off by an
// interrupted run is dropped). Messages: "<file>: line N: ...".
StatusOr<RowTable> ReadRows(const std::string& path);
// The same from the file's text (`jsonl`: JSON Lines, else CSV); messages
// start "line N: ".
StatusOr<RowTable> ParseRows(const std::string& text, bool jsonl);

// sweep-summary's groups, best, table and plots: apps/sweep_summary.h.

}  // namespace tebvs::app

#endif  // TEBVS_APPS_SWEEP_H_
