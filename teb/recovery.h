// What teb_local_planner's ROS plugin does around its planner every control
// cycle, as a library class: a closed loop (tebvs simulate's TEB and TEB-VS
// planners, or a user's own loop) hands it the window of the global path
// ahead, it prepares the cycle's Problem, the loop plans, and it is told the
// outcome. Its behaviours (docs/simulation.md, "Recovery"):
//  - a local goal clear of obstacles: a window whose end the footprint does
//    not clear by min_obstacle_dist ends instead at its farthest point that
//    it clears (recovery.clear_local_goal; tebvs);
//  - via-points every trajectory.global_plan_viapoint_sep along the window;
//  - the shrinking horizon after infeasible plans: the window halved while a
//    plan was infeasible within recovery.shrink_horizon_min_duration
//    (teb_local_planner's shrink_horizon_backup);
//  - a fresh band along a detour that keeps min_obstacle_dist after
//    recovery.fresh_band_after infeasible plans in a row (tebvs);
//  - backing off recovery.back_off_distance straight back after
//    recovery.back_off_after infeasible plans in a row, where the footprint
//    clears the way (tebvs);
//  - oscillation detection (moving averages of v / max_vel_x and omega /
//    max_vel_theta over oscillation_filter_duration below oscillation_v_eps
//    and oscillation_omega_eps with omega changing sign more than once) and
//    its recovery: a preferred turning direction for at least
//    oscillation_recovery_min_duration (teb_local_planner's), which the
//    caller applies through optimization.prefer_rotdir (the
//    weight_prefer_rotdir term); while it holds and the window is cut short
//    by an obstacle, the window's farthest clear point is the local goal and
//    the way there is routed round the blockage (recovery.oscillation_detour;
//    tebvs).
// Each cycle's actions come back as a bit set (RecoveryAction) for the trace.
// Part of teb/: it uses collision/ (clearance) and the detour search. One
// object per robot, used from one thread.
#ifndef TEBVS_TEB_RECOVERY_H_
#define TEBVS_TEB_RECOVERY_H_

#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tebvs/core/options.h"
#include "tebvs/core/problem.h"
#include "tebvs/core/result.h"

namespace tebvs {

class CollisionScene;

// The actions of one cycle, a bit set.
enum RecoveryAction : int {
  kRecoveryNone = 0,
  kRecoveryClearGoal = 1 << 0,      // the local goal moved back, clear
  kRecoveryShrinkHorizon = 1 << 1,  // the window halved
  kRecoveryFreshBand = 1 << 2,      // a fresh band along a clear detour
  kRecoveryBackOff = 1 << 3,        // reversing instead of planning
  kRecoveryOscillation = 1 << 4,    // a turning direction preferred
  kRecoveryDetour = 1 << 5,  // oscillating at a blockage: routed round it
};
// "clear_goal+shrink_horizon", ...; "" for none. The names, in bit order:
// clear_goal, shrink_horizon, fresh_band, back_off, oscillation, detour.
std::string RecoveryActionsName(int actions);

// The window of the global path a cycle plans along.
struct PlanWindow {
  StartState state;        // the measured robot
  GoalState goal;          // the local goal at the end of `path`
  bool final_goal = true;  // `goal` is the real goal (never moved)
  std::vector<Vec2> path;  // robot, ..., goal; fewer than 2: straight
  double time = 0.0;       // [s], increasing
};

// teb_local_planner's FailureDetector on a time window: the commands of the
// last oscillation_filter_duration seconds.
class OscillationDetector {
 public:
  // `v` and `omega` as sent at `time`; the robot's limits normalize them.
  void Add(double time, double v, double omega, const RobotOptions& robot,
           const RecoveryOptions& options);
  // Oscillating: the window spans at least half the filter duration, both
  // means below their eps and omega changed sign more than once.
  bool oscillating() const { return oscillating_; }
  void Reset() {
    samples_.clear();
    oscillating_ = false;
  }

 private:
  struct Sample {
    double t, v, omega;
  };
  std::deque<Sample> samples_;
  bool oscillating_ = false;
};

class PlanSupervisor {
 public:
  struct Prepared {
    int actions = kRecoveryNone;
    // The caller resets its planner's band before planning (Planner::Reset).
    bool fresh_band = false;
    // Set: do not plan this cycle, send this command (backing off).
    std::optional<VelocityCommand> command;
    // The turning direction preferred by the oscillation recovery: +1 left
    // (counter-clockwise), -1 right, 0 none. The caller plans with
    // optimization.prefer_rotdir set to it (teb_local_planner's
    // weight_prefer_rotdir term; tebvs simulate does).
    int preferred_rotation = 0;
  };

  // Fills problem->start, goal, initial_path and via_points from `window`
  // and the recovery state; `scene` (the problem's obstacles; null: none)
  // is what the goal and the detour must clear, with its moving obstacles
  // where they are at window.time (the scene's time 0, as the band predicts
  // them; tebvs simulate moves them there). The rest of `problem` (robot,
  // options) is the caller's and is read, not changed.
  Prepared Prepare(const PlanWindow& window, const CollisionScene* scene,
                   Problem* problem);
  // The cycle's outcome: `usable` a plan whose command was sent (false:
  // failed, infeasible or diverged), `sent` the command the robot got.
  void Record(bool usable, const VelocityCommand& sent, double time,
              const PlannerConfig& config);
  void Reset();

  int infeasible_in_row() const { return infeasible_in_row_; }
  int preferred_rotation() const { return preferred_rotation_; }

 private:
  int infeasible_in_row_ = 0;
  double last_infeasible_ = -std::numeric_limits<double>::infinity();
  double back_off_until_ = -std::numeric_limits<double>::infinity();
  VelocityCommand back_off_command_;
  OscillationDetector detector_;
  double last_oscillation_ = -std::numeric_limits<double>::infinity();
  int preferred_rotation_ = 0;
  bool detour_started_ = false;  // this oscillation's fresh band is given
  double measured_omega_ = 0.0;
};

// Helpers, exposed for tests and users with their own loop.

// Arc length of a polyline.
double PathLength(const std::vector<Vec2>& path);
// `path` cut at arc length `s` (its first point kept; `s` beyond the end:
// the whole path), and the direction of the path there.
std::vector<Vec2> CutPath(const std::vector<Vec2>& path, double s,
                          double* heading);
// Points every `separation` of arc length along `path` from its start,
// before its end (teb_local_planner's updateViaPointsContainer on a
// polyline); none for separation <= 0.
std::vector<Vec2> ViaPointsAlong(const std::vector<Vec2>& path,
                                 double separation);
// The arc length of the farthest point of `path` (sampled every `step`,
// its end included) where `footprint_spec` headed along the path clears
// `scene` by `min_dist` at `time`, and with `sweep` > 0 at every time up to
// time + sweep (sampled every 0.1 s, at most 1000 times: moving obstacles
// along their prediction); nullopt when no sampled point after the start
// does.
std::optional<double> FarthestClearPoint(const CollisionScene& scene,
                                         const FootprintSpec& footprint_spec,
                                         const std::vector<Vec2>& path,
                                         double min_dist, double time,
                                         double step, double sweep = 0.0);

// A plan whose objective (chi-squared: the sum of squared residuals at the
// end) exceeds divergence_detection_max_chi_squared is diverged
// (teb_local_planner's hasDiverged) when divergence_detection_enable is on.
bool PlanDiverged(const Result& result, const RecoveryOptions& options);

}  // namespace tebvs

#endif  // TEBVS_TEB_RECOVERY_H_
