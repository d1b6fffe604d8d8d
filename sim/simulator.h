// The closed-loop simulation of one scenario with one local planner and one
// seed: every control period the planner gets the measured state and the local
// goal on the global path, the simulated robot (sim/robot_model.h) executes
// its command, and the true pose is checked for collisions with the real
// footprint (collision/scene.h) and for the goal. Metrics follow
// ../shared/spec/problem-format.md ("Scenario") and docs/simulation.md.
#ifndef TEBVS_SIM_SIMULATOR_H_
#define TEBVS_SIM_SIMULATOR_H_

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tebvs/core/result.h"
#include "tebvs/core/se2.h"
#include "tebvs/core/status.h"
#include "tebvs/sim/local_planner.h"
#include "tebvs/sim/robot_model.h"
#include "tebvs/sim/scenario.h"

namespace tebvs {

enum class MotionPhase { kRotation, kLinear };
const char* MotionPhaseName(MotionPhase p);
// The phase of a command: rotation when its turning radius |v| / |omega| is
// below `phase_radius` (|v| < phase_radius |omega|), linear otherwise
// (including a stop). The same rule for every planner.
MotionPhase PhaseOf(const VelocityCommand& command, double phase_radius);

// The local goal on a global path: the point `lookahead` metres of arc length
// ahead of the robot's progress (the nearest path point, searched forward from
// `prune_distance` metres of arc length behind the last progress, so that a
// path passing near itself is not skipped and a robot that backed off finds
// itself again: teb_local_planner's global_plan_prune_distance), its heading
// the path's direction there (with `overwrite_orientation`, the mean
// direction over the next 0.1 m, and the goal's heading within 0.1 m of the
// path's end: global_plan_overwrite_orientation); the final goal once the path
// ends within the lookahead. Without a path the goal is the target.
class PathFollower {
 public:
  PathFollower(std::vector<Vec2> path, const GoalState& goal, double lookahead,
               double prune_distance = 0.0, bool overwrite_orientation = false);
  // Sets input->goal, ->final_goal and ->path for a robot at `p`.
  void Target(const Pose2& p, PlannerInput* input);
  // Arc length of the path from the robot's projection (the last Target) to
  // its end [m]; 0 without a path.
  double Remaining() const;

 private:
  std::vector<Vec2> path_;
  std::vector<double> s_;  // arc length at each vertex
  GoalState goal_;
  double lookahead_;
  double prune_distance_;
  bool overwrite_orientation_;
  double progress_ = 0.0;  // arc length of the robot's projection
};

struct TraceSample {
  double t = 0.0;
  Pose2 pose;                             // true pose
  double v = 0.0, vy = 0.0, omega = 0.0;  // executed velocity
  VelocityCommand command;                // computed at t
  double planning_ms = 0.0;
  MotionPhase phase = MotionPhase::kLinear;
  double clearance = 0.0;  // of the true pose (+inf without obstacles)
  bool plan_ok = true;
  PlanStatus plan_status = PlanStatus::kConverged;
  int plan_poses = 0;                   // poses of the planned trajectory
  int plan_iterations = 0;              // PlannerOutput::iterations
  double plan_clearance_excess = -1.0;  // PlannerOutput::clearance_excess_...
  int recovery = 0;                     // PlannerOutput::recovery
  // Obstacles the planner was given: the world's (map cells aside), or with
  // perception the perceived ones (sim/perception.h).
  int obstacles_seen = 0;
  // Distance from the pose the robot believes it is at in the map frame (the
  // white-noise pose, or odometry's estimated map pose) to the true pose [m].
  double localization_error = 0.0;
  // With perception: wall time of this cycle's laser scan, costmap update
  // and obstacle list (Perception::Sense, ForTeb / ForDwa) [ms]; 0 without.
  double perception_ms = 0.0;
  // Seconds from t until `command` takes effect (simulation.command_latency,
  // plus the plan's wall time with measured_latency); 0: at once.
  double latency = 0.0;
  bool has_command = true;  // false for the final state after the last cycle
};

// Mean, standard deviation and variance (population: divided by n, so that
// variance = std^2 as in the paper's Table I) of a sample.
struct VariationStats {
  int count = 0;
  double mean = 0.0, stddev = 0.0, variance = 0.0;
};
VariationStats Stats(const std::vector<double>& values);

// The series of command variation: |dv| and |domega| between consecutive
// commands, each pair in the motion phase of its later command. They index
// VariationSamples and the `variation` arrays of the metrics.
enum VariationSeries : int {
  kDvRotation,
  kDomegaRotation,
  kDvLinear,
  kDomegaLinear,
  kVariationSeriesCount
};
// "dv_rotation", "domega_rotation", "dv_linear", "domega_linear".
const char* VariationSeriesName(VariationSeries s);

using VariationSamples = std::array<std::vector<double>, kVariationSeriesCount>;
VariationSamples CommandVariation(const std::vector<TraceSample>& trace);

// Mean, median, 95th percentile (nearest rank) and maximum of a sample of
// times; all 0 for none.
struct TimeStats {
  double mean = 0.0, p50 = 0.0, p95 = 0.0, max = 0.0;
};
TimeStats TimesOf(const std::vector<double>& values);

enum class Outcome { kReached, kCollision, kTimeout };
const char* OutcomeName(Outcome o);

struct RunMetrics {
  Outcome outcome = Outcome::kTimeout;
  bool reached = false;
  double time = 0.0;                // simulated time at the end of the run [s]
  double end_position_error = 0.0;  // m from the goal at the end
  double end_heading_error = 0.0;   // rad
  double path_length = 0.0;         // m driven
  std::optional<double> min_clearance;  // none without obstacles
  int collisions = 0;                   // entries into collision
  int cycles = 0;
  int failed_plans = 0;  // cycles without a usable plan (the robot stopped)
  TimeStats plan_ms;     // planning time per cycle
  std::array<VariationStats, kVariationSeriesCount> variation;  // by series
};

// The p-quantile (0..1, nearest rank) of `values`; 0 for none.
double Quantile(std::vector<double> values, double p);

// What the planner saw at one cycle, for plots (PathsSvg): the laser scan,
// the costmap's lethal cells and the obstacle list it was given.
struct PerceptionSnapshot {
  int cycle = 0;
  double t = 0.0;
  Pose2 pose;  // true pose
  // With perception: the last scan's origin (map frame, the true pose when it
  // scanned) and the end points of its returns (beams without one left out).
  bool has_scan = false;
  Pose2 scan_origin;
  std::vector<Vec2> scan_hits;
  // With perception: the centres of the costmap's lethal cells in the
  // planner's frame, squares of `cell_size` turned by `cell_angle`.
  std::vector<Vec2> costmap_cells;
  double cell_size = 0.0;
  double cell_angle = 0.0;
  // The obstacles the planner was given, in its frame (which is the map
  // frame up to the localization error, docs/simulation.md "Frames"): the
  // perceived ones, or the world's with moving ones where they are at t.
  std::vector<Obstacle> obstacles;
};

struct RunResult {
  std::string planner;
  int64_t seed = 0;
  RunMetrics metrics;
  std::vector<TraceSample> trace;  // one per cycle, then the final state
  std::vector<PerceptionSnapshot>
      snapshots;  // SimulateOptions::snapshot_cycles
};

// Runs `planner` ("dwa", "teb" or "teb_vs") on `scenario` with `seed`. An
// error Status for invalid input only.
StatusOr<RunResult> Simulate(const Scenario& scenario,
                             const std::string& planner, int64_t seed);

// The same with a planner of the caller's (e.g. one with its own settings).
// `on_cycle`, if set, is called after every cycle (progress).
StatusOr<RunResult> Simulate(
    const Scenario& scenario, LocalPlanner* planner, int64_t seed,
    const std::function<void(const TraceSample&)>& on_cycle = nullptr);

// Options of one run beyond the scenario.
struct SimulateOptions {
  // Called after every cycle (progress, dumps).
  std::function<void(const TraceSample&)> on_cycle;
  // The 0-based cycles whose PerceptionSnapshot is kept (RunResult::snapshots,
  // in cycle order; cycles the run does not reach are left out).
  std::vector<int> snapshot_cycles;
};
StatusOr<RunResult> Simulate(const Scenario& scenario, LocalPlanner* planner,
                             int64_t seed, const SimulateOptions& options);

// A long run: drives back and forth between the scenario's start and goal
// (the global path reversed on every return, the goal heading turned round)
// for `cycles` control cycles, never stopping at a collision, keeping no trace
// (memory stays what the planner needs). `on_cycle` gets the cycle index and
// its sample. For the long-run test and bench/long_run.
struct LoopStats {
  int cycles = 0;
  int legs = 0;  // goals reached
  int collisions = 0;
  int failed_plans = 0;
};
StatusOr<LoopStats> SimulateLoop(
    const Scenario& scenario, LocalPlanner* planner, int64_t seed, int cycles,
    const std::function<void(int, const TraceSample&)>& on_cycle = nullptr);

}  // namespace tebvs

#endif  // TEBVS_SIM_SIMULATOR_H_
