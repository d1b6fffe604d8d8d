// The seam between the planner loop (teb/) and a method that solves each round
// differently: TEB-VS's ADMM coordinator (admm/) implements it. The planner
// builds the problem (with the split families bound), then hands each round to
// the solver.
#ifndef TEBVS_TEB_ROUND_SOLVER_H_
#define TEBVS_TEB_ROUND_SOLVER_H_

#include <array>
#include <vector>

#include "core/band.h"
#include "core/problem.h"
#include "core/result.h"
#include "teb/banded_lm.h"
#include "teb/teb_problem.h"

namespace tebvs {

struct RoundOutcome {
  int lm_iterations = 0;  // trials, as stats.ceres_iterations counts them
  bool converged = false;
  bool time_limit = false;
  bool failed = false;
};

class RoundSolver {
 public:
  virtual ~RoundSolver() = default;
  // Families whose constraints take the split form (given to TebProblem).
  virtual std::array<bool, kNumFamilies> SplitFamiliesFor(
      const Problem& problem) const = 0;
  // Called at the start of a plan; `warm` when the band was warm-started.
  virtual void BeginPlan(const Problem& problem, bool warm) = 0;
  // Solves one round on `problem` (built on `band`; `rebuilt` when it is new
  // this round). `last_round`: no resize follows, iterate to convergence.
  // `time_left` <= 0: unlimited.
  virtual RoundOutcome SolveRound(TebProblem* problem, const Band& band,
                                  bool rebuilt, bool last_round,
                                  const BandedLmOptions& lm, double time_left,
                                  Result* result) = 0;
};

}  // namespace tebvs

#endif  // TEBVS_TEB_ROUND_SOLVER_H_
