// The numbers a penalty form needs per constraint component: weight
// (teb_local_planner's weight_*), penalty epsilon, and an optional run-time
// weight multiplier. Also teb_local_planner's penalty helpers, for reference
// implementations and tests.
#ifndef TEBVS_COSTS_PENALTY_SPEC_H_
#define TEBVS_COSTS_PENALTY_SPEC_H_

#include <array>

namespace ceres {
class CostFunction;
}

namespace tebvs {

class CostArena;

template <int N>
struct PenaltySpec {
  std::array<double, N> weight{};  // w_i >= 0
  std::array<double, N>
      epsilon{};  // margin pulling bound i inside (inequalities)
  const double* scale = nullptr;   // multiplies w_i when not null ...
  std::array<bool, N> unscaled{};  // ... except for the components marked here
  // TEB-VS. Components marked `split` take the augmented-Lagrangian form
  // instead of the penalty, reading their state through these pointers (the
  // state belongs to the ADMM coordinator, teb/split_state.h; the values
  // change between solves without a rebuild):
  //   inequality, slack given:  r = sqrt(rho) (g + v + eta / rho)
  //   inequality, slack null:   r = sqrt(rho) max(0, g + eta / rho)
  //                             (the slack minimized jointly with x)
  //   equality:                 r = sqrt(gamma) (c + zeta / gamma)
  // While *active is false (TEB-VS's classic phase) they take the penalty
  // form like the other components.
  std::array<bool, N> split{};
  const double* slack = nullptr;       // v per component (inequalities)
  const double* multiplier = nullptr;  // eta (zeta for equalities)
  const double* rho = nullptr;         // rho (gamma for equalities)
  const bool* active = nullptr;        // null: always split
  // While *active is false and *no_margin true, the split components' penalty
  // drops its epsilon (prices only the excess beyond the bound).
  const bool* no_margin = nullptr;
  // Where the cost function is placed (costs/cost_arena.h; the assembly's
  // TebProblem owns it); null: the heap.
  CostArena* arena = nullptr;
};

// Builds a spec whose components take weights in the pattern given (e.g. {w_v,
// w_v, w_w, w_w}).
template <int N>
PenaltySpec<N> MakeSpec(const std::array<double, N>& weight,
                        const std::array<double, N>& eps,
                        const double* scale = nullptr) {
  PenaltySpec<N> s;
  s.weight = weight;
  s.epsilon = eps;
  s.scale = scale;
  return s;
}

// teb_local_planner's penalty helpers (penalties.h), kept as the reference the
// penalty form reproduces: penaltyBoundToInterval(x, a, b, eps) is max(0, x -
// (b - eps)) above the interval and max(0, (a + eps) - x) below;
// penaltyBoundFromBelow(x, a, eps) is max(0, a + eps - x).
inline double PenaltyBoundToInterval(double x, double a, double b, double eps) {
  if (x < a + eps) return -x + (a + eps);
  if (x <= b - eps) return 0.0;
  return x - (b - eps);
}
inline double PenaltyBoundToInterval(double x, double a, double eps) {
  return PenaltyBoundToInterval(x, -a, a, eps);
}
inline double PenaltyBoundFromBelow(double x, double a, double eps) {
  return x >= a + eps ? 0.0 : -x + (a + eps);
}

}  // namespace tebvs

#endif  // TEBVS_COSTS_PENALTY_SPEC_H_
