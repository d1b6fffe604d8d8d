// `tebvs bench PROBLEM.json... [--method=teb|teb_vs] [--reps=N] [--warm=K]
// [--out=FILE.csv] [--PARAM=...]`: times plans in-process the way
// ../shared/bench/teb_local_planner_bench does (docs/formats.md, "tebvs
// bench"). Cold: a fresh planner, one plan; warm: a fresh planner called K
// times, the K-th timed. Only Plan() is timed.
#ifndef TEBVS_APPS_BENCH_COMMAND_H_
#define TEBVS_APPS_BENCH_COMMAND_H_

#include <string>
#include <vector>

#include "core/problem.h"
#include "core/result.h"
#include "core/status.h"

namespace tebvs::app {

// One problem and stage: the timings of `reps` plans and what the plans gave.
struct BenchRow {
  std::string scenario;  // the file's name without folder and .json
  std::string stage;     // "cold" or "warm"
  int reps = 0;
  double t_min_ms = 0.0, t_median_ms = 0.0, t_max_ms = 0.0;
  int poses = 0;            // of the last timed plan
  double duration_s = 0.0;  // of the last timed plan
  // The worst over the timed plans, teb_local_planner_bench's columns: the
  // forward and backward velocity excess from the trajectory's segment
  // velocities (omni: vx), the rest from Result::violations.
  double max_vel_viol = 0.0;
  double max_vel_back_viol = 0.0;
  double max_theta_viol = 0.0;
  double max_acc_viol = 0.0;
  double max_theta_acc_viol = 0.0;
  std::string method;     // "teb" or "teb_vs"
  std::string status;     // the last timed plan's status
  double first_ms = 0.0;  // the first timed plan of this row
  long first_faults = 0;  // page faults (minor) of that plan
  long last_faults = 0;   // and of the last timed plan
};

// Times `problem` (with its method): a cold row, and a warm row unless
// `warm` is 0. reps >= 1, warm >= 0. An error Status when a plan is refused
// (invalid input).
StatusOr<std::vector<BenchRow>> BenchProblem(const Problem& problem,
                                             const std::string& scenario,
                                             int reps, int warm);

// The CSV (a header and one line per row), the columns of
// teb_local_planner_bench's summary.csv, then `method`.
std::string BenchCsv(const std::vector<BenchRow>& rows);

// The rows as a Markdown table for the terminal.
std::string BenchTable(const std::vector<BenchRow>& rows);

// The command; returns the program's exit code.
int RunBench(const std::vector<std::string>& inputs);

}  // namespace tebvs::app

#endif  // TEBVS_APPS_BENCH_COMMAND_H_
