// The planner interface: one object per robot, Plan() once per control cycle.
// The first call initializes a band; later calls warm-start from the previous
// band (passed poses dropped, start moved) unless the goal moved farther than
// force_reinit_new_goal_dist or turned more than force_reinit_new_goal_angular.
// A Planner holds no global state: two planners in two threads share nothing.
#ifndef TEBVS_TEB_PLANNER_H_
#define TEBVS_TEB_PLANNER_H_

#include <memory>

#include "tebvs/core/band.h"
#include "tebvs/core/problem.h"
#include "tebvs/core/result.h"
#include "tebvs/core/status.h"

namespace tebvs {

class CollisionScene;
class RoundSolver;

// Solver choices that are implementation details rather than TEB parameters.
struct SolverSettings {
  // Solve each round with BandedLevenbergMarquardt (teb/banded_lm.h: Ceres's LM
  // iteration on the band's banded J^T J) instead of ceres::Solve on the same
  // residual blocks. Measured on reference_A: see README "Benchmarks". Requires
  // dt_bound_with_manifold.
  bool banded_solver = true;
  // How dt >= dt_min is kept: a manifold that cannot cross it (default, fewer
  // Jacobian evaluations) or Ceres parameter bounds.
  bool dt_bound_with_manifold = true;
  // Ceres linear solver: sparse normal Cholesky (default) or dense QR, for
  // comparison.
  bool dense_linear_solver = false;
  // Levenberg-Marquardt's first trust region radius in every round. Ceres's
  // default (1e4) is close to Gauss-Newton: on a fresh band most steps are
  // rejected and later rounds stall (reference_A: 4 of 5 steps rejected per
  // round, acceleration excess 1.45 m/s^2). 1 to 10 converge within 4 x 5
  // iterations (0.06 m/s^2).
  double initial_trust_region_radius = 1.0;
  // Floor of LM's damping diagonal (Ceres default 1e-6). Ceres damps with
  // diag(J^T J), g2o with lambda * I; directions of almost no curvature (an
  // omni robot's headings) then get almost no damping and steps 10^4 times the
  // radius. 0.1 restores g2o-like behaviour: examples/omni.json acceleration
  // excess 1.14 -> 0.05 m/s^2, other examples unchanged.
  double min_lm_diagonal = 0.1;
};

class Planner {
 public:
  Planner();
  explicit Planner(SolverSettings settings);
  // With a solver for method teb_vs (admm/: tebvs::MakePlanner() installs the
  // ADMM coordinator). A planner without one rejects teb_vs.
  Planner(SolverSettings settings, std::shared_ptr<RoundSolver> split_solver);
  ~Planner();
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  // Plans for `problem` (method teb). Returns an error Status for invalid
  // input; otherwise a Result whose status says how good it is.
  StatusOr<Result> Plan(const Problem& problem);

  // Forgets the previous band: the next Plan() initializes afresh.
  void Reset();
  // The band of the last Plan() (empty before the first).
  const Band& band() const;
  // The collision scene of the last Plan() (null without obstacles). It is
  // kept, not rebuilt, while the problem's obstacles, map,
  // include_dynamic_obstacles and unknown_is_occupied stay the same: a map is
  // read once, not every control cycle.
  std::shared_ptr<const CollisionScene> scene() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tebvs

#endif  // TEBVS_TEB_PLANNER_H_
