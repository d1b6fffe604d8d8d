// Classic TEB's round solvers (internal): the banded Levenberg-Marquardt
// (teb/banded_lm.h) and ceres::Solve on the same residual blocks.
#ifndef TEBVS_TEB_ROUND_SOLVERS_H_
#define TEBVS_TEB_ROUND_SOLVERS_H_

#include <optional>

#include "ceres/solver.h"
#include "teb/round_solver.h"

namespace tebvs {

// A solver without split families (classic TEB's rounds).
class ClassicRoundSolver : public RoundSolver {
 public:
  void BeginPlan(const Problem&, bool) override {}
};

class BandedLmRoundSolver : public ClassicRoundSolver {
 public:
  RoundSummary SolveRound(const Round& round, Result* result) override;

 private:
  // The solver of the last round's problem (Round::rebuilt says when the
  // problem is new; the pointer guards a caller that does not set it).
  std::optional<BandedLevenbergMarquardt> solver_;
  const TebProblem* solver_problem_ = nullptr;
};

// ceres::Solve with `options` (max_num_iterations and the time limit are set
// per round from Round::lm and Round::time_left).
class CeresRoundSolver : public ClassicRoundSolver {
 public:
  explicit CeresRoundSolver(const ceres::Solver::Options& options)
      : options_(options) {}
  RoundSummary SolveRound(const Round& round, Result* result) override;

 private:
  ceres::Solver::Options options_;
};

// The summary of a banded LM solve as a round's (time_limit -> kTimeLimit).
RoundSummary FromBandedLm(const BandedLmSummary& s);

// ceres::Solve's per-iteration records as Result::solver_history rows of
// round `round` (teb/round_solvers.cc says how they map).
std::vector<SolverIteration> FromCeresIterations(
    int round, const std::vector<ceres::IterationSummary>& iterations);

}  // namespace tebvs

#endif  // TEBVS_TEB_ROUND_SOLVERS_H_
