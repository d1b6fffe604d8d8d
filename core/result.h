// The outcome of one plan: termination state, the trajectory with time stamps
// and velocities, the command, violations recomputed from the returned band,
// and solver statistics.
#ifndef TEBVS_CORE_RESULT_H_
#define TEBVS_CORE_RESULT_H_

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tebvs/core/options.h"

namespace tebvs {

enum class PlanStatus {
  kConverged,
  kIterationLimit,
  kTimeLimit,
  kInfeasible,
  kFailed
};
const char* PlanStatusName(PlanStatus s);

struct TrajectoryPoint {
  double t = 0.0;
  double x = 0.0, y = 0.0, theta = 0.0;
  double v = 0.0;   // of the segment starting here (last point: goal velocity)
  double vy = 0.0;  // omni robots
  double omega = 0.0;
};

// Result::command says whether it may be sent: `safe` is false when the plan
// failed or is infeasible, and then the velocities are 0 and `reason` says
// why. Stop the robot and Reset() the planner, as teb_local_planner does (a
// failed plan has reset it already). Result::band_command keeps the band's
// own command either way.
struct VelocityCommand {
  VelocityCommand() = default;
  // A command that may be sent: {v, vy, omega[, steering_angle]}.
  VelocityCommand(double v_in, double vy_in, double omega_in,
                  double steering_angle_in = 0.0)
      : v(v_in),
        vy(vy_in),
        omega(omega_in),
        steering_angle(steering_angle_in) {}
  double v = 0.0;
  double vy = 0.0;
  double omega = 0.0;
  double steering_angle = 0.0;  // car-like robots: atan(wheelbase * omega / v)
  bool safe = true;             // may be sent to the robot
  std::string reason;           // why not, when !safe
};

// The largest amount by which the band exceeds each limit (0 if none), in the
// limit's unit.
struct Violations {
  double velocity = 0.0;  // m/s (omni: vx, vy and the translational limit)
  double angular_velocity = 0.0;      // rad/s
  double acceleration = 0.0;          // m/s^2 (omni: ax and ay)
  double angular_acceleration = 0.0;  // rad/s^2
  double kinematics = 0.0;            // |non-holonomic residual| (0 for omni)
  double clearance = 0.0;  // m below min_obstacle_dist, poses and between
  double clearance_at_poses = 0.0;  // the same at the poses only
  double turning_radius = 0.0;      // m below min_turning_radius (car-like)
  // Families added to the table in core/families.h as TEBVS_EXTRA, by name.
  std::map<std::string, double> extra;
};
// Every figure of `v` by name, in the order of the result JSON: the fields
// above, then `extra`.
std::vector<std::pair<std::string, double>> NamedViolations(
    const Violations& v);

struct PlanStats {
  int poses = 0;
  double solve_time_ms = 0.0;
  int outer_iterations = 0;
  // Levenberg-Marquardt steps tried, accepted or rejected, over every round
  // and x-step (one row each in Result::solver_history). ceres::Solve: its
  // Summary::iterations without iteration 0, the starting point.
  int ceres_iterations = 0;
  int successful_steps = 0;  // of them accepted (g2o's iterations)
  int admm_iterations = 0;
  // The ADMM iteration whose band was returned when it was not the last one
  // (the best iterate of the last round, admm/admm.h); 0: the last.
  int admm_returned_iteration = 0;
  // A fixed-rho warm plan that went on with rho growth because its split
  // clearance was still beyond admm.warm_escalation_clearance.
  bool admm_escalated = false;
  // A warm TEB-VS plan planned again from a fresh band because it ended
  // beyond admm.warm_fallback_clearance inside min_obstacle_dist.
  bool warm_fallback = false;
  int problem_builds = 0;
  std::map<std::string, double>
      cost;  // final cost per term family (Ceres 1/2 |r|^2)
};

struct AdmmIteration {
  int iteration = 0;
  double augmented_lagrangian = 0.0;
  double objective = 0.0;
  double primal_residual = 0.0;  // max |g + v|, |c|
  double dual_residual = 0.0;    // rho max |v_k - v_{k-1}| (every iteration)
  double rho = 0.0;
  int ceres_iterations = 0;
  // The stopping test's figures (admm/admm.h): the tolerances the residuals
  // were tested against (absolute + relative part), Boyd's dual residual
  // rho |J_g^T (v_k - v_{k-1})|_inf and the stationarity |grad_x L(x, eta,
  // zeta)|_inf. The last three need the Jacobian of the split constraints,
  // formed only where the primal test passes or the penalty rule reads them:
  // -1 elsewhere (and left out of the result JSON).
  double primal_tolerance = 0.0;
  double dual_tolerance = -1.0;
  double stationarity = -1.0;
  double jt_dual_residual = -1.0;
};

// One step of a Levenberg-Marquardt solve (classic rounds and TEB-VS's
// x-steps), after Ceres's IterationSummary.
struct SolverIteration {
  int round = 0;      // the plan's outer round (0-based)
  int iteration = 0;  // the trial within that round's solve (1-based)
  double cost = 0.0;  // after the step if it was accepted, else before it
  double cost_change = 0.0;          // decrease of the cost (0 if rejected)
  double step_norm = 0.0;            // |step| in the band's unknowns
  double trust_region_radius = 0.0;  // the radius the step was taken with
  bool step_is_successful = false;   // accepted
  // TEB-VS: the ADMM iteration whose x-step this is (1-based, counted over
  // the plan as admm_history's); 0 for classic rounds.
  int admm_iteration = 0;
};

// One band of a plan in distinctive topologies (homotopy/class_planner.h):
// its homotopy class, cost and outcome. Result::candidates lists every band
// of that plan, the chosen one marked.
struct CandidateBand {
  // The class: the H-signature [re, im] in the complex plane, or with moving
  // obstacles one value per obstacle of the space-time signature.
  bool space_time = false;
  std::vector<double> signature;
  double cost = 0.0;  // selection cost (infinite when infeasible or failed)
  bool feasible = false;
  bool chosen = false;
  bool initial_plan_class = false;  // the class of the initial path
  bool warm = false;                // continued from the previous plan's band
  bool planned = true;              // false: skipped, max_solve_time spent
  // Why the band was not a choice and is not kept ("duplicate class",
  // "detour backwards", "too long", "max_solve_time"); empty otherwise.
  std::string dropped;
  PlanStatus status = PlanStatus::kFailed;
  double duration = 0.0;
  std::vector<TrajectoryPoint> trajectory;
};

struct Result {
  PlanStatus status = PlanStatus::kFailed;
  std::string message;  // why, in words
  Method method = Method::kTeb;
  bool feasible = true;
  std::vector<TrajectoryPoint> trajectory;
  VelocityCommand command;       // to send: zero and !safe unless usable
  VelocityCommand band_command;  // the band's command, even when not safe
  double duration = 0.0;
  std::optional<double> min_clearance;  // none without obstacles
  Violations violations;
  PlanStats stats;
  std::vector<AdmmIteration> admm_history;
  // Every LM step of every round (classic TEB with either solver, TEB-VS's
  // x-steps), in order; the result JSON's "solver_history".
  std::vector<SolverIteration> solver_history;
  std::vector<std::string> warnings;
  // Planning in distinctive topologies: every candidate band (empty for a
  // single band).
  std::vector<CandidateBand> candidates;
};

}  // namespace tebvs

#endif  // TEBVS_CORE_RESULT_H_
