// `tebvs sweep-summary`: rows of sweep outputs grouped by method and the
// values of swept parameters; objectives with a direction, the best group
// among the successful rows, per-problem normalisation against a baseline
// setting, and the plots (a line per method with error bars against one
// parameter, or one heatmap per method over two). Pure logic: the command
// (flags, files) is in apps/sweep_command.cc.
#ifndef TEBVS_APPS_SWEEP_SUMMARY_H_
#define TEBVS_APPS_SWEEP_SUMMARY_H_

#include <map>
#include <string>
#include <vector>

#include "apps/sweep.h"
#include "core/status.h"

namespace tebvs::app {

// A metric and whether larger is better.
struct Objective {
  std::string metric;
  bool maximize = false;
  // "time_s (min)", "min_clearance_m (max)".
  std::string Label() const;
};

// The direction of a metric named without one: larger is better for
// feasible, reached and min_clearance_m, smaller for every other metric.
bool LargerIsBetter(const std::string& metric);

// "name[:min|max][,name[:min|max]...]" (--metric), each name one of `known`.
// Messages start with "--metric: ".
StatusOr<std::vector<Objective>> ParseObjectives(
    const std::string& text, const std::vector<std::string>& known);

// "name=value[;name=value...]" (--baseline; ',' also separates): the
// setting every row is divided by. Names are swept parameters or "method".
StatusOr<std::map<std::string, std::string>> ParseBaseline(
    const std::string& text);

struct SummaryOptions {
  std::vector<std::string> by;
  std::vector<Objective> objectives;  // the first picks the best
  // Empty: raw values. Else each row's objectives are divided by those of the
  // row of the same problem, method, seed and other parameters at this
  // setting (its own problem's baseline).
  std::map<std::string, std::string> baseline;
};

// A successful row: status is not "error", and feasible (problems) or
// reached (scenarios) is 1 where the column exists.
struct SummaryGroup {
  std::string method;
  std::vector<std::string> by_values;
  int count = 0;   // rows
  int failed = 0;  // rows that are not successful
  // Over all rows, by metric (min: the smallest value).
  std::map<std::string, double> mean, stddev, min;
  // Objectives over the successful rows (ratios to the baseline with
  // SummaryOptions::baseline), and how many rows they hold.
  std::map<std::string, double> objective_mean, objective_stddev;
  std::map<std::string, int> objective_count;
};

// The groups sorted by method, then by the numeric value of each `by` column.
// Errors name the flag (--by, --baseline).
StatusOr<std::vector<SummaryGroup>> Summarize(const RowTable& table,
                                              const SummaryOptions& options);
// All rows, no objectives: the means, spreads and failure counts only.
StatusOr<std::vector<SummaryGroup>> Summarize(
    const RowTable& table, const std::vector<std::string>& by);

// The best group, -1 when no group has a value of the first objective: the
// lowest share of failed rows first (feasibility before speed), then the
// first objective's mean in its direction, later objectives breaking ties.
int BestGroup(const std::vector<SummaryGroup>& groups,
              const std::vector<Objective>& objectives);

// The Pareto front of the first two objectives: among the groups with a
// value of both and the lowest share of failed rows, those that no other is
// as good as in both and better than in one; indices in `groups` order.
// Empty with fewer than two objectives.
std::vector<int> ParetoFront(const std::vector<SummaryGroup>& groups,
                             const std::vector<Objective>& objectives);

// What was swept and over what: "time_s (min) by rho x dt_ref: 20 problems,
// 3 methods, 3 seeds, 540 rows (12 failed)".
std::string SummaryTitle(const RowTable& table, const SummaryOptions& options,
                         const std::vector<SummaryGroup>& groups);

// The Markdown table under a "## title" line: per group the rows, failed
// rows, the objectives (mean and sample sd over the successful rows), other
// metrics over all rows, and the smallest min_clearance_m; the best group's
// method marked "*", with two or more objectives a "pareto" column (yes on
// the front), and a footer that says how the best was chosen.
std::string SummaryTable(const std::vector<SummaryGroup>& groups,
                         const SummaryOptions& options,
                         const std::string& title);

// Whether parameter values (distinct, any order) are spread geometrically
// (all > 0, the largest at least 10 times the smallest, and steps more even
// in log than in linear scale): such axes are drawn logarithmic.
bool GeometricValues(std::vector<double> values);

// The plot of the first objective. One `by` parameter: its mean against the
// parameter, one line per method, error bars of one sample sd (the spread
// over problems and seeds), the best group ringed. Two: one heatmap per
// method, a cell per setting (class="cell", data-x / data-y / data-mean /
// data-failed attributes), the best cell outlined (class="cell best"). With
// two or more objectives, below: every group's means of the first two
// (x, y), the Pareto front ringed (class="pareto") and joined, each front
// point labelled with its setting.
std::string SummarySvg(const std::vector<SummaryGroup>& groups,
                       const SummaryOptions& options, const std::string& title);

}  // namespace tebvs::app

#endif  // TEBVS_APPS_SWEEP_SUMMARY_H_
