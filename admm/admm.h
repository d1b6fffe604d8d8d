// The TEB-VS coordinator (method.md section 4): every split inequality p(x) <=
// 0 gets a slack v >= 0 and a multiplier eta, every split equality c(x) = 0 a
// multiplier zeta. One iteration:
//   x-step:  the augmented TEB solve on the same problem (banded
//   Levenberg-Marquardt), whose
//            split residuals read v, eta, zeta, rho, gamma
//   v     <- max(0, -p(x) - eta / rho)
//   eta   <- eta + rho (p(x) + v)        (>= 0 by construction)
//   zeta  <- zeta + gamma c(x)
// Stops (Boyd et al. 2011, 3.3) when the primal residual max(|p + v|, |c|) <=
// primal_tolerance + primal_relative_tolerance * max(|p|, |v|, |c|) and
// Boyd's dual residual rho |J_p^T (v_new - v_old)| (and, with
// check_stationarity, |grad F + J_p^T eta + J_c^T zeta|) <= dual_tolerance +
// dual_relative_tolerance * max(|grad F|, |J_p^T eta|, |J_c^T zeta|) (max
// norms over the band's unknowns); else at max_iterations (the last round goes
// on up to max_extra_iterations more while the primal residual is above
// primal_tolerance), or at the time budget, which returns the round's best
// iterate. Penalty: rho_growth doubles rho (and gamma) while the primal
// residual is above its tolerance and did not fall to a quarter; adaptive_rho
// replaces that rule by OSQP's, rho *= sqrt((primal / its scale) / (dual / its
// scale)) every rho_update_interval iterations when the factor is beyond [1/5,
// 5], within [rho0 / max_rho_factor, rho0 * max_rho_factor]. The multipliers
// are stored unscaled, so nothing needs rescaling. Moving obstacles are
// re-predicted at the band's stamps before every x-step
// (repredict_moving_obstacles). State
// is carried over when the problem is rebuilt (band resized, obstacles
// re-associated) and from one plan to the next: each split component takes the
// state of the component of the same term, index and obstacle whose anchor pose
// was nearest (poses within 0.5 m).
#ifndef TEBVS_ADMM_ADMM_H_
#define TEBVS_ADMM_ADMM_H_

#include "tebvs/teb/planner.h"

namespace tebvs {

// The closed-form updates of one split inequality; returns the new (v, eta) and
// its primal
// (|g + v|) and dual (rho |v - v_old|) residuals.
struct InequalityUpdate {
  double slack, multiplier, primal, dual;
};
InequalityUpdate UpdateInequality(double g, double slack, double multiplier,
                                  double rho);

// A planner whose method teb_vs runs the ADMM coordinator (teb runs classic TEB
// as always).
// Its solver settings are each problem's config.solver ...
Planner MakePlanner();
// ... or fixed to `settings`.
Planner MakePlanner(SolverSettings settings);

}  // namespace tebvs

#endif  // TEBVS_ADMM_ADMM_H_
