// Classic TEB's round solvers.
#include "teb/round_solvers.h"

#include <algorithm>

namespace tebvs {

RoundSummary FromBandedLm(const BandedLmSummary& s) {
  RoundSummary out;
  out.trials = s.iterations;
  out.successful_steps = s.successful_steps;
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
  // One solver per problem: a round on the problem of the round before reuses
  // it; a rebuilt problem resets it (a new solver in the old one's buffers).
  if (!solver_) {
    solver_.emplace(round.problem->MakeBandedSolver());
    solver_problem_ = round.problem;
  } else if (round.rebuilt || solver_problem_ != round.problem) {
    round.problem->ResetBandedSolver(&*solver_);
    solver_problem_ = round.problem;
  }
  BandedLmSummary s = solver_->Solve(lm);
  for (SolverIteration& it : s.history) {
    it.round = round.index;
    result->solver_history.push_back(it);
  }
  return FromBandedLm(s);
}

// Ceres's iterations as round `round`'s records. Summary::iterations starts
// with iteration 0, the starting point (no step; Ceres counts it among its
// num_successful_steps), which is left out; each later one is a trial, whose
// radius is the one its predecessor left. A step that meets the function or
// parameter tolerance is neither taken nor listed by Ceres.
std::vector<SolverIteration> FromCeresIterations(
    int round, const std::vector<ceres::IterationSummary>& iterations) {
  std::vector<SolverIteration> out;
  for (size_t k = 1; k < iterations.size(); ++k) {
    const ceres::IterationSummary& it = iterations[k];
    SolverIteration record;
    record.round = round;
    record.iteration = it.iteration;
    record.cost = it.cost;
    record.cost_change = it.step_is_successful ? it.cost_change : 0.0;
    record.step_norm = it.step_norm;
    record.trust_region_radius = iterations[k - 1].trust_region_radius;
    record.step_is_successful = it.step_is_successful;
    out.push_back(record);
  }
  return out;
}

RoundSummary CeresRoundSolver::SolveRound(const Round& round, Result* result) {
  ceres::Solver::Options options = options_;
  options.max_num_iterations = round.lm.max_iterations;
  if (round.time_left > 0) options.max_solver_time_in_seconds = round.time_left;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &round.problem->problem(), &summary);
  RoundSummary out;
  for (const SolverIteration& it :
       FromCeresIterations(round.index, summary.iterations)) {
    ++out.trials;
    out.successful_steps += it.step_is_successful ? 1 : 0;
    result->solver_history.push_back(it);
  }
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
