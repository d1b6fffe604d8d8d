// The round solvers (internal to the library): banded Levenberg-Marquardt and
// ceres::Solve for classic TEB (teb/round_solvers.h), TEB-VS's ADMM coordinator
// (admm/). One interface, one termination enum, one per-iteration record
// (core/result.h, SolverIteration; modelled on Ceres's IterationSummary).
// Planner::Plan builds the problem of each round (with the split families the
// solver asks for bound), hands it to the solver and reads only the summary.
#ifndef TEBVS_TEB_ROUND_SOLVER_H_
#define TEBVS_TEB_ROUND_SOLVER_H_

#include <array>
#include <string>

#include "core/band.h"
#include "core/families.h"
#include "core/problem.h"
#include "core/result.h"
#include "teb/banded_lm.h"
#include "teb/teb_problem.h"

namespace tebvs {

enum class RoundTermination {
  kConverged,       // the solver's stopping test passed
  kIterationLimit,  // its iterations ran out
  kTimeLimit,       // the plan's max_solve_time ran out
  kFailed           // the band could not be evaluated
};

struct RoundSummary {
  RoundTermination termination = RoundTermination::kIterationLimit;
  // LM steps tried, accepted or rejected (stats.ceres_iterations): the rows
  // the round added to Result::solver_history.
  int trials = 0;
  int successful_steps = 0;  // of them accepted (stats.successful_steps)
  std::string message;       // why it failed
};

// One round's problem and limits.
struct Round {
  TebProblem* problem = nullptr;  // built on `band`
  Band* band = nullptr;           // the problem's values live here
  int index = 0;                  // 0-based round of this plan
  // The problem is new this round: solvers keep per-problem state (the banded
  // solver and its buffers) until a round says so.
  bool rebuilt = false;
  bool last = false;       // no resize follows: iterate to convergence
  BandedLmOptions lm;      // the inner iteration's settings
  double time_left = 0.0;  // <= 0: unlimited
};

class RoundSolver {
 public:
  virtual ~RoundSolver() = default;
  // The split state the plan's problems bind to (null: classic TEB), set up
  // for the plan by BeginPlan.
  virtual SplitState* split_state() { return nullptr; }
  // Called at the start of a plan; `warm` when the band was warm-started.
  virtual void BeginPlan(const Problem& problem, bool warm) = 0;
  // Solves one round; may append to result->admm_history and
  // result->solver_history.
  virtual RoundSummary SolveRound(const Round& round, Result* result) = 0;
};

}  // namespace tebvs

#endif  // TEBVS_TEB_ROUND_SOLVER_H_
