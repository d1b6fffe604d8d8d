// The local-planner interface of the closed-loop simulation: once per control
// cycle the planner gets the robot's measured state, the local goal and the
// global path ahead, and returns a velocity command and its diagnostics.
// Implementations: classic TEB and TEB-VS (teb/ and admm/, warm-started from
// the previous band and multipliers every cycle, as teb_local_planner does)
// and DWA (sim/dwa.h). A local planner is used from one thread; two of them
// share nothing.
#ifndef TEBVS_SIM_LOCAL_PLANNER_H_
#define TEBVS_SIM_LOCAL_PLANNER_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tebvs/core/problem.h"
#include "tebvs/core/result.h"
#include "tebvs/core/status.h"

namespace tebvs {

struct PlannerInput {
  StartState state;        // measured pose and velocity
  GoalState goal;          // the local goal (or the final goal)
  bool final_goal = true;  // `goal` is the scenario's goal
  std::vector<Vec2> path;  // the global path ahead: robot, ..., local goal
  double time = 0.0;       // simulation time (moving obstacles) [s]
  // With perception (sim/perception.h): the obstacles the planner sees, in
  // its frame, standing still; they replace the world's obstacles and map.
  std::optional<std::vector<Obstacle>> obstacles;
};

struct PlannerOutput {
  VelocityCommand command;
  bool ok = true;       // false: no usable plan, `command` is a stop
  std::string message;  // why not, in words
  PlanStatus status = PlanStatus::kConverged;  // TEB's status; DWA: converged
  std::vector<TrajectoryPoint> plan;           // the planned trajectory, if any
  int iterations = 0;  // TEB: solver (Ceres) iterations; DWA: samples scored
  // TEB: the plan's violations.clearance_at_poses (metres inside
  // min_obstacle_dist at its poses); -1: not a TEB plan (DWA).
  double clearance_excess_at_poses = -1.0;
  // TEB and TEB-VS: the recovery actions of the cycle (RecoveryAction bits,
  // teb/recovery.h; RecoveryActionsName); 0 for none and for DWA.
  int recovery = 0;
};

class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  virtual const char* name() const = 0;
  // Computes a command. An error Status only for invalid input (the first
  // cycle of a bad scenario); a failed plan is `ok = false` with a stop.
  virtual StatusOr<PlannerOutput> Compute(const PlannerInput& input) = 0;
  // Forgets any state carried between cycles.
  virtual void Reset() = 0;
  // The exact problem the last Compute() planned (TEB and TEB-VS; null for
  // DWA), for replay: ProblemToJson (core/problem_json.h), `tebvs simulate
  // --dump_problems`.
  virtual const Problem* last_problem() const { return nullptr; }
  // The candidate bands of the last Compute() (TEB and TEB-VS with
  // homotopy.enable_homotopy_class_planning: Result::candidates; empty with
  // one band, and for DWA), for `tebvs simulate --plot_candidates_cycles`.
  virtual const std::vector<CandidateBand>& last_candidates() const {
    static const std::vector<CandidateBand> kNone;
    return kNone;
  }
};

// "dwa", "teb" or "teb_vs" over `world` (robot, obstacles at time 0, map,
// options; its start and goal are ignored). A world with via-points is
// refused (InvalidArgument naming /problem/via_points): closed loop follows
// the global path.
StatusOr<std::unique_ptr<LocalPlanner>> MakeLocalPlanner(
    const std::string& name, const Problem& world);

}  // namespace tebvs

#endif  // TEBVS_SIM_LOCAL_PLANNER_H_
