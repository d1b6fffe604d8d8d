// The ADMM coordinator of TEB-VS.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "admm/admm_coordinator.h"

namespace tebvs {

InequalityUpdate UpdateInequality(double g, double slack, double multiplier,
                                  double rho) {
  InequalityUpdate u;
  u.slack = std::max(0.0, -g - multiplier / rho);
  // eta + rho (g + v) with v as above, written as max(0, eta + rho g): the same
  // value, and exactly non-negative (the sum form rounds to -1e-16).
  u.multiplier = std::max(0.0, multiplier + rho * g);
  u.primal = std::abs(g + u.slack);
  u.dual = rho * std::abs(u.slack - slack);
  return u;
}

std::array<bool, kNumFamilies> AdmmCoordinator::SplitFamiliesFor(
    const Problem& p) const {
  std::array<bool, kNumFamilies> f = SplitFamilies(p.config.admm);
  // Families the robot does not have stay unsplit (their terms are not built
  // anyway).
  if (p.config.robot.kinematics != Kinematics::kCarLike) {
    f[static_cast<int>(Family::kTurningRadius)] = false;
  }
  return f;
}

void AdmmCoordinator::BeginPlan(const Problem& p, bool warm) {
  options_ = p.config.admm;
  heading_scale_ = p.config.robot.max_vel_x / p.config.robot.max_vel_theta;
  iterations_ = 0;
  radius_ = 0.0;
  last_primal_ = std::numeric_limits<double>::infinity();
  bool moving = false;
  for (const Obstacle& o : p.obstacles) {
    // Moving whether the planner predicts it or not (without
    // include_dynamic_obstacles it is static within a plan, yet it moves from
    // one plan to the next all the same).
    moving = moving || (o.dynamic && (o.velocity.x != 0 || o.velocity.y != 0));
  }
  const bool carried = warm && rho0_ == options_.rho && !saved_.empty();
  fixed_rho_ = carried && !moving && !options_.warm_rho_growth;
  if (!warm || rho0_ != options_.rho) {
    saved_.clear();
  } else {
    // Every warm plan starts at the initial penalties and carries the *scaled*
    // multipliers eta / rho: the residual shift eta / rho the next x-step sees
    // is the one the last plan ended with. Carrying the grown rho ratcheted it
    // to max_rho_factor within a few cycles, and carrying eta unscaled into
    // the initial rho multiplied that shift by up to 1000 (after a ramped
    // cold plan, a fixed-rho warm plan then jumped: 4 infeasible plans and a
    // 2.4 MB larger band in test/sim/long_run_test.cc). After a fixed-rho plan
    // rho_ is the initial rho and the multipliers pass unchanged.
    for (Saved& sv : saved_) sv.multiplier *= options_.rho / rho_;
  }
  rho0_ = rho_ = options_.rho;
  gamma_ = options_.gamma;
}

namespace {

constexpr double kMatchRadius = 0.5;  // m: farther anchors never match

// Saved components bucketed by (term, component, obstacle) and the 0.5 m cell
// of their anchor, so that matching a band of n components against the
// previous one is O(n), not O(n^2) (a 470-pose band with 1000 obstacles spent
// tens of milliseconds in the pairwise search, past its time budget).
struct CellKey {
  std::string_view term;
  int component, obstacle;
  int64_t cx, cy;
  bool operator==(const CellKey& o) const {
    return component == o.component && obstacle == o.obstacle && cx == o.cx &&
           cy == o.cy && term == o.term;
  }
};
struct CellKeyHash {
  size_t operator()(const CellKey& k) const {
    size_t h = std::hash<std::string_view>()(k.term);
    for (int64_t v : {int64_t{k.component}, int64_t{k.obstacle}, k.cx, k.cy})
      h = h * 1000003u ^ std::hash<int64_t>()(v);
    return h;
  }
};
int64_t Cell(double v) {
  return static_cast<int64_t>(std::floor(v / kMatchRadius));
}

}  // namespace

void AdmmCoordinator::Attach(TebProblem* problem, const Band& band) {
  std::vector<double> g;
  double objective = 0;
  problem->rho() = rho_;
  problem->gamma() = gamma_;
  problem->EvaluateSplit(&g, &objective);
  std::unordered_map<CellKey, std::vector<const Saved*>, CellKeyHash> cells;
  cells.reserve(saved_.size());
  for (const Saved& s : saved_) {
    cells[{s.term, s.component, s.obstacle, Cell(s.anchor.x()),
           Cell(s.anchor.y())}]
        .push_back(&s);
  }
  const auto& comps = problem->split_components();
  for (size_t k = 0; k < comps.size(); ++k) {
    const SplitComponent& c = comps[k];
    const Pose2& a = band.pose(c.anchor_pose);
    const Saved* best = nullptr;
    double best_d = kMatchRadius;
    // The distance is at least the planar one, so the 3 x 3 cells around the
    // anchor hold every candidate.
    const int64_t cx = Cell(a.x()), cy = Cell(a.y());
    for (int64_t x = cx - 1; x <= cx + 1; ++x) {
      for (int64_t y = cy - 1; y <= cy + 1; ++y) {
        auto it = cells.find({c.term, c.component, c.obstacle, x, y});
        if (it == cells.end()) continue;
        for (const Saved* s : it->second) {
          const double d = std::hypot(
              std::hypot(s->anchor.x() - a.x(), s->anchor.y() - a.y()),
              heading_scale_ * NormalizeAngle(s->anchor.theta() - a.theta()));
          if (d < best_d) best_d = d, best = s;
        }
      }
    }
    if (best != nullptr) {
      *c.slack = best->slack;
      *c.multiplier = best->multiplier;
    } else {
      *c.slack = c.equality
                     ? 0.0
                     : std::max(0.0, -g[k]);  // feasible slack, no price yet
      *c.multiplier = 0.0;
    }
  }
}

void AdmmCoordinator::Save(const TebProblem& problem, const Band& band) {
  saved_.clear();
  for (const SplitComponent& c : problem.split_components()) {
    saved_.push_back({c.term, c.component, c.obstacle, band.pose(c.anchor_pose),
                      *c.slack, *c.multiplier});
  }
}

namespace {

// Whether a round runs ADMM iteration `it` (0-based within the round) after
// `iterations` of the plan. Rounds that resize the band get one iteration; the
// last one iterates to convergence. (Spreading the iterations over the rounds
// instead, so that autoResize runs between them, did not keep the band of
// examples/obstacles.json off its obstacles either: docs/design.md, Known
// failures.) The last round also continues past max_iterations, up to
// max_extra_iterations more, while the primal residual is above its
// tolerance.
bool MoreIterations(const AdmmOptions& options, bool last_round, bool fixed_rho,
                    int it, int iterations, double last_primal) {
  const int max_iterations = fixed_rho && options.warm_max_iterations > 0
                                 ? options.warm_max_iterations
                                 : options.max_iterations;
  if (!last_round) return it < 1 && iterations < max_iterations;
  // The extra iterations serve the rho ramp; a fixed-rho warm plan stops
  // at max_iterations (more of them did not bring its primal residual under
  // the tolerance and doubled its time: docs/design.md, "In closed loop").
  return iterations < max_iterations ||
         (!fixed_rho && last_primal > options.primal_tolerance &&
          iterations < options.max_iterations + options.max_extra_iterations);
}

// The banded LM options of one x-step, `spent` seconds into a round that may
// take `time_left` (0: unlimited), continuing from trust region `radius`.
BandedLmOptions XStepOptions(const BandedLmOptions& lm,
                             const AdmmOptions& options, bool fixed_rho,
                             double radius, double time_left, double spent) {
  BandedLmOptions x_step = lm;
  const int inner = fixed_rho && options.warm_x_step_iterations > 0
                        ? options.warm_x_step_iterations
                        : options.x_step_iterations;
  if (inner > 0) x_step.max_iterations = inner;
  // Continue with the trust region the previous x-step ended with: restarting
  // from the initial radius spends every short x-step on damped steps.
  if (radius > 0) x_step.initial_trust_region_radius = radius;
  if (time_left > 0)
    x_step.max_time_seconds = std::max(time_left - spent, 1e-6);
  return x_step;
}

// Appends an x-step's LM steps, marked with the round and the ADMM iteration,
// to the plan's history.
void AppendSteps(int round, int admm_iteration,
                 std::vector<SolverIteration>* steps,
                 std::vector<SolverIteration>* history) {
  for (SolverIteration& step : *steps) {
    step.round = round;
    step.admm_iteration = admm_iteration;
    history->push_back(step);
  }
}

// The augmented Lagrangian and the residuals after a multiplier update.
struct DualUpdate {
  double lagrangian, primal, dual;
};

// The v- and multiplier steps for constraint values `g` at the new x (whose
// objective is `objective`), in place in the components.
DualUpdate UpdateMultipliers(const std::vector<SplitComponent>& comps,
                             const std::vector<double>& g, double objective,
                             double gamma, double rho) {
  double lagrangian = objective, primal = 0, dual = 0;
  for (size_t k = 0; k < comps.size(); ++k) {
    const SplitComponent& c = comps[k];
    // L at the new iterate (x, v, eta, zeta after their updates), the
    // quantity of the paper's Lemma 1.
    if (c.equality) {
      *c.multiplier += gamma * g[k];
      lagrangian += *c.multiplier * g[k] + 0.5 * gamma * g[k] * g[k];
      primal = std::max(primal, std::abs(g[k]));
    } else {
      const InequalityUpdate u =
          UpdateInequality(g[k], *c.slack, *c.multiplier, rho);
      const double r = g[k] + u.slack;
      lagrangian += u.multiplier * r + 0.5 * rho * r * r;
      *c.slack = u.slack;
      *c.multiplier = u.multiplier;
      primal = std::max(primal, u.primal);
      dual = std::max(dual, u.dual);
    }
  }
  return {lagrangian, primal, dual};
}

// The penalty update after an iteration with residuals `primal` and `dual`:
// true if rho (and gamma with it) changed.
bool UpdatePenalty(const AdmmOptions& options, bool fixed_rho, double primal,
                   double dual, double last_primal, double rho0, double* rho,
                   double* gamma) {
  if (options.rho_growth && !fixed_rho && primal > options.primal_tolerance &&
      primal > 0.25 * last_primal) {
    // The method of multipliers' rule: the primal residual did not fall to a
    // quarter.
    const double next = std::min(*rho * 2.0, rho0 * options.max_rho_factor);
    *gamma *= next / *rho;
    *rho = next;
    return true;
  }
  if (options.adaptive_rho && !fixed_rho) {
    double factor = 1.0;
    if (primal > 10.0 * dual) factor = 2.0;
    if (dual > 10.0 * primal) factor = 0.5;
    const double next = std::clamp(*rho * factor, rho0 * 1e-2, rho0 * 1e4);
    *gamma *= next / *rho;
    *rho = next;
    return true;
  }
  return false;
}

}  // namespace

// One round: ADMM iterations (x-step by banded LM, then the v- and multiplier
// steps and the penalty update) until the round's iteration budget, its time
// or convergence.
RoundSummary AdmmCoordinator::SolveRound(const Round& round, Result* result) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  TebProblem* const problem = round.problem;
  const Band& band = *round.band;
  const double time_left = round.time_left;
  RoundSummary out;
  out.termination = RoundTermination::kIterationLimit;
  if (round.rebuilt) Attach(problem, band);
  problem->rho() = rho_;
  problem->gamma() = gamma_;
  const auto& comps = problem->split_components();
  std::vector<double> g;
  for (int it = 0; MoreIterations(options_, round.last, fixed_rho_, it,
                                  iterations_, last_primal_);
       ++it) {
    const double spent =
        std::chrono::duration<double>(Clock::now() - t0).count();
    // The plan's first ADMM iteration always runs (minimum progress, as the
    // planner's first round and the solver's first iteration).
    if (time_left > 0 && spent >= time_left && iterations_ > 0) {
      out.termination = RoundTermination::kTimeLimit;
      break;
    }
    BandedLmSummary s = problem->MakeBandedSolver().Solve(XStepOptions(
        round.lm, options_, fixed_rho_, radius_, time_left, spent));
    out.trials += s.iterations;
    out.successful_steps += s.successful_steps;
    AppendSteps(round.index, iterations_ + 1, &s.history,
                &result->solver_history);
    radius_ = std::max(s.final_trust_region_radius,
                       round.lm.initial_trust_region_radius);
    if (s.termination == BandedLmSummary::Termination::kFailure) {
      out.termination = RoundTermination::kFailed;
      out.message = "the band could not be evaluated";
      break;
    }
    double objective = 0;
    problem->EvaluateSplit(&g, &objective);
    const DualUpdate d = UpdateMultipliers(comps, g, objective, gamma_, rho_);
    ++iterations_;
    result->admm_history.push_back({iterations_, d.lagrangian, objective,
                                    d.primal, d.dual, rho_, s.iterations});
    result->stats.admm_iterations = iterations_;
    if (d.primal <= options_.primal_tolerance &&
        d.dual <= options_.dual_tolerance) {
      out.termination = RoundTermination::kConverged;
      break;
    }
    if (UpdatePenalty(options_, fixed_rho_, d.primal, d.dual, last_primal_,
                      rho0_, &rho_, &gamma_)) {
      problem->rho() = rho_;
      problem->gamma() = gamma_;
    }
    last_primal_ = d.primal;
  }
  Save(*problem, band);
  return out;
}

Planner MakePlanner() { return Planner(std::make_shared<AdmmCoordinator>()); }

Planner MakePlanner(SolverSettings settings) {
  return Planner(settings, std::make_shared<AdmmCoordinator>());
}

}  // namespace tebvs
