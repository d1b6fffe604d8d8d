// The choice among the bands of a plan in distinctive topologies, after
// teb_local_planner's HomotopyClassPlanner::selectBestTeb() and
// deletePlansDetouringBackwards(): pure functions of the bands' figures, so
// that they are tested without planning.
#ifndef TEBVS_HOMOTOPY_SELECTION_H_
#define TEBVS_HOMOTOPY_SELECTION_H_

#include <map>
#include <string>
#include <vector>

#include "core/options.h"
#include "core/result.h"

namespace tebvs {

// The selection cost of a plan: its final cost per term family (Ceres 1/2
// |r|^2) summed, the obstacle families times selection_obst_cost_scale, the
// via-points times selection_viapoint_cost_scale, and with
// selection_alternative_time_cost the time term replaced by the duration.
// Infinite for a failed or infeasible plan.
double SelectionCost(const Result& result, const HomotopyOptions& options);

struct SelectionEntry {
  double cost = 0.0;           // SelectionCost
  bool selectable = true;      // planned, not pruned
  bool last_best = false;      // the band chosen by the previous plan
  bool initial_class = false;  // in the class of the initial path
};

// The switching state carried from plan to plan.
struct SwitchState {
  bool switched_before = false;
  double last_switch_time = 0.0;  // [s], the caller's clock
};

// Index of the chosen entry, -1 if none is selectable with a finite cost:
// the least cost, the last best's times selection_cost_hysteresis and the
// initial class's times selection_prefer_initial_plan; a switch away from the
// last best is blocked within switching_blocking_period of the last switch.
int SelectBand(const std::vector<SelectionEntry>& entries,
               const HomotopyOptions& options, double time, SwitchState* state);

// Heading of a band's start: from the first pose towards the first one
// farther than `length` from it; false if none is.
bool StartHeading(const std::vector<TrajectoryPoint>& trajectory, double length,
                  double* heading);

// Why a band is a detour relative to the best band (empty: it is not):
// "detour backwards" if its start heading differs from the best's by more
// than detours_orientation_tolerance, "too long" if its duration is more
// than max_ratio_detours_duration_best_duration times the best's (at least
// 1 s).
std::string DetourReason(const std::vector<TrajectoryPoint>& band,
                         double band_duration,
                         const std::vector<TrajectoryPoint>& best,
                         double best_duration, const HomotopyOptions& options);

}  // namespace tebvs

#endif  // TEBVS_HOMOTOPY_SELECTION_H_
