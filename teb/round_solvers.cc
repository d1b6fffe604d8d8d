// Classic TEB's round solvers.
#include "teb/round_solvers.h"

#include <algorithm>

namespace tebvs {

RoundSummary FromBandedLm(const BandedLmSummary& s) {
  RoundSummary out;
  out.trials = s.iterations;
  if (s.termination == BandedLmSummary::Termination::kFailure) {
    out.termination = RoundTermination::kFailed;
    out.message = "the band could not be evaluated";
  } else if (s.termination == BandedLmSummary::Termination::kConvergence) {
    out.termination = RoundTermination::kConverged;
  } else {
    out.termination = s.time_limit ? RoundTermination::kTimeLimit
                                   : RoundTermination::kIterationLimit;
  }
  return out;
}

RoundSummary BandedLmRoundSolver::SolveRound(const Round& round,
                                             Result* result) {
  BandedLmOptions lm = round.lm;
  lm.max_time_seconds = std::max(round.time_left, 0.0);
  BandedLmSummary s = round.problem->MakeBandedSolver().Solve(lm);
  for (SolverIteration& it : s.history) {
    it.round = round.index;
    result->solver_history.push_back(it);
  }
  return FromBandedLm(s);
}

RoundSummary CeresRoundSolver::SolveRound(const Round& round, Result*) {
  ceres::Solver::Options options = options_;
  options.max_num_iterations = round.lm.max_iterations;
  if (round.time_left > 0) options.max_solver_time_in_seconds = round.time_left;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &round.problem->problem(), &summary);
  RoundSummary out;
  out.trials = summary.num_successful_steps + summary.num_unsuccessful_steps;
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS:
      out.termination = RoundTermination::kConverged;
      break;
    case ceres::FAILURE:
    case ceres::USER_FAILURE:
      out.termination = RoundTermination::kFailed;
      out.message = "Ceres: " + summary.message;
      break;
    case ceres::NO_CONVERGENCE:
      out.termination = RoundTermination::kIterationLimit;
      break;
  }
  return out;
}

}  // namespace tebvs
