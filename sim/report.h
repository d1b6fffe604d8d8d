// The outputs of `tebvs simulate` and `tebvs solve --svg`: the per-planner
// summary over seeds, report.json, report.md, one CSV trace per planner and
// seed, and SVG plots (the paths of every planner over the obstacles and map
// with equal aspect; v and omega over time; a single solution).
#ifndef TEBVS_SIM_REPORT_H_
#define TEBVS_SIM_REPORT_H_

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tebvs/core/problem.h"
#include "tebvs/core/result.h"
#include "tebvs/sim/scenario.h"
#include "tebvs/sim/simulator.h"

namespace tebvs {

// One planner over all its runs (seeds). Rates are fractions of the runs;
// time to goal is the mean over the runs that reached it; planning times and
// the command variation are pooled over every cycle of every run.
struct PlannerSummary {
  std::string planner;
  int runs = 0;
  double success_rate = 0.0, collision_rate = 0.0, timeout_rate = 0.0;
  std::optional<double> mean_time_to_goal;
  double mean_end_position_error = 0.0, mean_end_heading_error = 0.0;
  double mean_path_length = 0.0;
  std::optional<double> min_clearance;
  int collisions = 0;
  int failed_plans = 0;
  int cycles = 0;
  TimeStats plan_ms;  // planning time per cycle
  std::array<VariationStats, kVariationSeriesCount> variation;  // by series
};

// Summarizes the runs of `planner` among `runs`.
PlannerSummary Summarize(const std::vector<RunResult>& runs,
                         const std::string& planner);

// report.json: the scenario's metadata, the seeds, per planner its summary
// and every run's metrics.
std::string ReportJson(const Scenario& scenario,
                       const std::vector<std::string>& planners,
                       const std::vector<RunResult>& runs);
// report.md: the same as tables, the paper's Table I per phase.
std::string ReportMarkdown(const Scenario& scenario,
                           const std::vector<std::string>& planners,
                           const std::vector<RunResult>& runs);
// One row per sample: t, x, y, theta, v, vy, omega (executed), v_cmd,
// vy_cmd, omega_cmd, planning_ms, phase, clearance, plan_ok, plan_status,
// plan_poses, plan_iterations, plan_clearance_excess, obstacles_seen,
// localization_error, latency, perception_ms, recovery (RecoveryActionsName,
// teb/recovery.h).
std::string TraceCsv(const RunResult& run);
// The paths of all runs (the first seed of each planner bold with time marks,
// other seeds thin) over the obstacles, the map (unknown cells too), moving
// obstacles along their path, start, goal and global path; below it the
// clearance over time of each planner's first seed; then one panel per
// snapshot of each planner's first run (RunResult::snapshots): the true
// obstacles, the costmap's lethal cells, the laser's rays and returns and the
// planner's obstacle list, each kind with its colour, class and legend entry.
std::string PathsSvg(const Scenario& scenario,
                     const std::vector<std::string>& planners,
                     const std::vector<RunResult>& runs);
// Commanded v and omega over time, the first seed of each planner; with
// `robot`, its limits as dashed lines (max_vel_x, -max_vel_x_backwards,
// +-max_vel_theta).
std::string VelocitySvg(const std::vector<std::string>& planners,
                        const std::vector<RunResult>& runs);
std::string VelocitySvg(const std::vector<std::string>& planners,
                        const std::vector<RunResult>& runs,
                        const std::optional<RobotOptions>& robot);
// One planned trajectory over its problem's obstacles and map, with the
// footprint along it; then v (and vy for omni robots), omega and the
// accelerations over time, each with its limits dashed.
std::string SolutionSvg(const Problem& problem, const Result& result);
// The map of SolutionSvg alone under `title`: the problem's obstacles, map
// and initial path, the chosen trajectory with footprints, and every other
// candidate band of Result::candidates thin and dashed (dropped ones dotted);
// `tebvs simulate --plot_candidates_cycles`.
std::string CandidatesSvg(const Problem& problem, const Result& result,
                          const std::string& title);
// A TEB-VS plan's ADMM history: log10 of the primal and dual residuals per
// iteration with their tolerances (dashed), and log10 rho below. A plan
// without ADMM iterations (classic TEB) gives the axes and a note.
std::string AdmmHistorySvg(const Result& result, const AdmmOptions& admm);

}  // namespace tebvs

#endif  // TEBVS_SIM_REPORT_H_
