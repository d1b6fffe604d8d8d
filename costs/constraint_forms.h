// The residual forms a constraint functor enters the least-squares problem in.
// A constraint functor computes only its constraint values g(x) (inequalities g
// <= 0) or c(x) (equalities c = 0); a form decides how they become residuals:
//
//   classic TEB (PenaltyForm):   r_i = s_i * max(0, g_i + eps_i)   (inequality)
//                                r_i = s_i * c_i                   (equality)
//   TEB-VS (augmented Lagrangian, split components of PenaltyForm):
//                                r_i = sqrt(rho) (g_i + v_i + eta_i / rho)
//                                r_i = sqrt(gamma) (c_i + zeta_i / gamma)
//   reading v, eta, zeta, rho, gamma through pointers fixed when the block is
//   added (costs/penalty_spec.h); the ADMM coordinator recovers g from r.
//
// Weight mapping. g2o (teb_local_planner) minimizes chi^2 = sum_i w_i e_i^2
// with the information matrix diag(w); Ceres minimizes 1/2 sum_i r_i^2. With
// s_i = sqrt(2 w_i) the two are equal term by term, so a band's Ceres cost
// equals teb_local_planner's chi^2 for the same weights
// (test/teb/teb_problem_test.cc checks it). `scale` (may be null) multiplies
// every w_i at evaluation time: obstacle weights grow by weight_adapt_factor
// each outer round without rebuilding the problem.
//
// This header includes Ceres autodiff: include it only from costs/*.cc.
#ifndef TEBVS_COSTS_CONSTRAINT_FORMS_H_
#define TEBVS_COSTS_CONSTRAINT_FORMS_H_

#include <array>
#include <cmath>
#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

#include "ceres/autodiff_cost_function.h"
#include "ceres/jet.h"
#include "costs/cost_arena.h"
#include "costs/penalty_spec.h"
#include "costs/window_jacobian.h"

namespace tebvs {

// A constraint may reshape its penalty: with `static constexpr bool
// kHasPenaltyShape = true` and a member
//   template <typename T> T PenaltyShape(int i, const T& shifted) const,
// an active inequality component of the penalty form is r_i = s_i *
// PenaltyShape(i, g_i + eps_i) instead of s_i * (g_i + eps_i)
// (teb_local_planner's obstacle_cost_exponent, costs/obstacle.h). The split
// form and the violations use g itself.
template <class C, class = void>
struct HasPenaltyShape : std::false_type {};
template <class C>
struct HasPenaltyShape<C, std::void_t<decltype(C::kHasPenaltyShape)>>
    : std::bool_constant<C::kHasPenaltyShape> {};

// A constraint may give its split (TEB-VS) components other values than its
// penalty: with `static constexpr bool kHasSplitForm = true` and a member
//   template <typename T> bool SplitForm(const T* p0, ..., T* g) const
// (the blocks operator() takes), an active split component's residual is
// formed from SplitForm's g_i, the penalty components (and the penalty form
// while *active is false) from operator()'s. The two must describe the same
// feasible set g <= 0; ComputeViolations reports operator()'s values
// (costs/turning_radius.h: the radius form for classic TEB, the angle form
// for TEB-VS).
template <class C, class = void>
struct HasSplitForm : std::false_type {};
template <class C>
struct HasSplitForm<C, std::void_t<decltype(C::kHasSplitForm)>>
    : std::bool_constant<C::kHasSplitForm> {};

template <class Constraint>
class PenaltyForm {
 public:
  static constexpr int kNum = Constraint::kNumConstraints;

  PenaltyForm(const Constraint& constraint, const PenaltySpec<kNum>& spec)
      : constraint_(constraint), spec_(spec) {
    for (int i = 0; i < kNum; ++i)
      sqrt_2w_[i] = std::sqrt(2.0 * spec.weight[i]);
  }

  // Whether, at the parameter values `p` (one pointer per parameter block),
  // every residual is the penalty's inactive 0: no split component is active
  // and each component is an inequality with g_i + eps_i not above 0 (eps_i
  // 0 for a split component under no_margin, as in Apply). The autodiff
  // evaluation then yields residuals T(0.0), whose value and derivatives are
  // +0 (PenaltyCost skips it). `p` holds Jets without derivatives
  // (ceres::Jet<double, 0>): their value parts go through the same operations
  // as the autodiff Jets' (Ceres divides a Jet by one reciprocal and a
  // product, not as doubles divide: on doubles g + eps came out -4e-17 where
  // the Jets gave +1e-17, and the block's Jacobian row was lost).
  // Whether Inactive is false whatever the values: an equality, or a split
  // component active (its augmented-Lagrangian residual is never left out).
  bool NeverInactive() const {
    if constexpr (Constraint::kIsEquality) {
      return true;
    } else {
      const bool split_active = spec_.active == nullptr || *spec_.active;
      for (int i = 0; i < kNum; ++i) {
        if (spec_.split[i] && split_active) return true;
      }
      return false;
    }
  }

  template <typename T, size_t... I>
  bool Inactive(T const* const* p, std::index_sequence<I...>) const {
    if constexpr (Constraint::kIsEquality) {
      return false;
    } else {
      if (NeverInactive()) return false;
      T g[kNum];
      if (!constraint_(p[I]..., g)) return false;
      for (int i = 0; i < kNum; ++i) {
        if (g[i] + T(Margin(i)) > T(0.0)) return false;  // as Apply shifts
      }
      return true;
    }
  }

  template <typename T>
  bool operator()(const T* p0, T* r) const {
    return Eval(r, p0);
  }
  template <typename T>
  bool operator()(const T* p0, const T* p1, T* r) const {
    return Eval(r, p0, p1);
  }
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, T* r) const {
    return Eval(r, p0, p1, p2);
  }
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, const T* p3,
                  const T* p4, T* r) const {
    return Eval(r, p0, p1, p2, p3, p4);
  }

 private:
  template <typename T, typename... P>
  bool Eval(T* r, const P*... p) const {
    if constexpr (HasSplitForm<Constraint>::value) {
      const int split = SplitActiveCount();
      if (split > 0) {
        T gs[kNum];
        if (!constraint_.SplitForm(p..., gs)) return false;
        if (split == kNum) return Apply(gs, gs, r);  // no penalty component
        T g[kNum];
        if (!constraint_(p..., g)) return false;
        return Apply(g, gs, r);
      }
    }
    T g[kNum];
    if (!constraint_(p..., g)) return false;
    return Apply(g, g, r);
  }

  // How many components take the split form now (0 while *active is false).
  int SplitActiveCount() const {
    if (spec_.active != nullptr && !*spec_.active) return 0;
    int n = 0;
    for (int i = 0; i < kNum; ++i) n += spec_.split[i] ? 1 : 0;
    return n;
  }

  // g: the penalty's values; gs: the split components' (g itself unless the
  // constraint has a split form).
  template <typename T>
  bool Apply(const T* g, const T* gs, T* r) const {
    const double scale = spec_.scale == nullptr ? 1.0 : std::sqrt(*spec_.scale);
    const bool split_active = spec_.active == nullptr || *spec_.active;
    for (int i = 0; i < kNum; ++i) {
      if (spec_.split[i] && split_active) {  // augmented Lagrangian (TEB-VS)
        const double rho = *spec_.rho;
        if constexpr (Constraint::kIsEquality) {
          r[i] = std::sqrt(rho) * (gs[i] + T(spec_.multiplier[i] / rho));
          continue;
        }
        // An inequality's shifts are added as scalars (to a Jet's value part
        // only): the values are the same sums; the derivative parts skip the
        // addition of T(shift)'s zeros, which changed nothing but turned a
        // -0 derivative into +0 (the band's and the split Jacobian's sums
        // start at +0, so they are bit for bit the same; docs/design.md,
        // "Speed"). (The equalities' one Jet addition stays: without it the
        // kinematics functor was inlined differently and cost more.)
        const T shifted = gs[i] + spec_.multiplier[i] / rho;
        if (spec_.slack != nullptr) {
          r[i] = std::sqrt(rho) * (shifted + spec_.slack[i]);
        } else {  // slack minimized with x
          r[i] = shifted > T(0.0) ? std::sqrt(rho) * shifted : T(0.0);
        }
        continue;
      }
      const double s = (spec_.unscaled[i] ? 1.0 : scale) * sqrt_2w_[i];
      if constexpr (Constraint::kIsEquality) {
        r[i] = s * g[i];
      } else {
        const T shifted = g[i] + T(Margin(i));
        if constexpr (HasPenaltyShape<Constraint>::value) {
          r[i] = shifted > T(0.0) ? s * constraint_.PenaltyShape(i, shifted)
                                  : T(0.0);
        } else {
          r[i] = shifted > T(0.0) ? s * shifted : T(0.0);
        }
      }
    }
    return true;
  }

  // Component i's penalty margin eps_i: none for a split component under
  // no_margin (the class planner's price, TebProblem::BandCostPerTerm).
  double Margin(int i) const {
    return spec_.split[i] && spec_.no_margin != nullptr && *spec_.no_margin
               ? 0.0
               : spec_.epsilon[i];
  }

  const Constraint constraint_;
  const PenaltySpec<kNum> spec_;
  std::array<double, kNum>
      sqrt_2w_;  // sqrt(2 w_i): Ceres cost equals g2o chi^2
};

// r = g: the bare constraint values, for derivative checks and for evaluating g
// with Ceres.
template <class Constraint>
class ValueForm {
 public:
  static constexpr int kNum = Constraint::kNumConstraints;
  explicit ValueForm(const Constraint& c) : constraint_(c) {}
  template <typename T>
  bool operator()(const T* p0, T* r) const {
    return constraint_(p0, r);
  }
  template <typename T>
  bool operator()(const T* p0, const T* p1, T* r) const {
    return constraint_(p0, p1, r);
  }
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, T* r) const {
    return constraint_(p0, p1, p2, r);
  }
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, const T* p3,
                  const T* p4, T* r) const {
    return constraint_(p0, p1, p2, p3, p4, r);
  }

 private:
  const Constraint constraint_;
};

// The body of ceres::AutoDiffCostFunction<Functor, kNumResiduals,
// Blocks...>::Evaluate (Ceres 2.1's header) on a functor the caller holds:
// plain evaluation without Jacobians, autodiff Jets with them. One of the two
// places tebvs calls Ceres's internal autodiff functions (VariadicEvaluate,
// AutoDifferentiate; PenaltyCost::EvaluateWindow below repeats
// AutoDifferentiate's steps with Make1stOrderPerturbations and ParameterDims):
// a Ceres upgrade that moves them breaks only these two, and EvaluateWindow's
// equivalence with Ceres 2.1's AutoDifferentiate must then be checked again
// (BandedLevenbergMarquardt.WindowJacobiansGiveTheSameBandBitForBit).
template <int kNumResiduals, int... Blocks, class Functor>
bool EvaluateAutoDiff(const Functor& functor, double const* const* parameters,
                      double* residuals, double** jacobians) {
  using Dims = typename ceres::SizedCostFunction<kNumResiduals,
                                                 Blocks...>::ParameterDims;
  if (jacobians == nullptr) {
    return ceres::internal::VariadicEvaluate<Dims>(functor, parameters,
                                                   residuals);
  }
  return ceres::internal::AutoDifferentiate<kNumResiduals, Dims>(
      functor, parameters, kNumResiduals, residuals, jacobians);
}

// The autodiff cost function of a constraint in the penalty form, which
// skips the autodiff evaluation when every residual is inactive
// (PenaltyForm::Inactive): residuals and Jacobian are then +0, as the Jets
// would give them, after one evaluation of g on Jets without derivatives
// instead of on the autodiff Jets (docs/design.md, "Speed (issue 17)").
template <class Constraint, int... Blocks>
class PenaltyCost final
    : public ceres::SizedCostFunction<Constraint::kNumConstraints, Blocks...>,
      public WindowJacobianCost {
 public:
  static constexpr int kNum = Constraint::kNumConstraints;
  PenaltyCost(const Constraint& c, const PenaltySpec<kNum>& spec)
      : form_(c, spec) {}
  // EvaluateAutoDiff on the form held here: the same Jets as an
  // AutoDiffCostFunction member, one allocation fewer per block (its
  // SizedCostFunction base holds a std::vector of the block sizes).
  // PenaltyCost.EqualsThePlainAutodiffCostToTheBit compares it with
  // AutoDiffCostFunction.
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    if (jacobians != nullptr && Inactive(parameters)) {
      constexpr int kSizes[] = {Blocks...};
      for (int i = 0; i < kNum; ++i) residuals[i] = 0.0;
      for (size_t k = 0; k < sizeof...(Blocks); ++k) {
        if (jacobians[k] == nullptr) continue;
        for (int j = 0; j < kNum * kSizes[k]; ++j) jacobians[k][j] = 0.0;
      }
      return true;
    }
    return EvaluateAutoDiff<kNum, Blocks...>(form_, parameters, residuals,
                                             jacobians);
  }
  // Evaluate with every Jacobian, the Jets' derivatives written by reversed
  // window column instead of Take1stOrderParts' per-block rows: the same
  // steps as ceres::internal::AutoDifferentiate (Ceres 2.1) up to there, so
  // the same values bit for bit.
  bool EvaluateWindow(double const* const* parameters, double* residuals,
                      double* rv, int stride, const int* first) const override {
    constexpr int kSizes[] = {Blocks...};
    constexpr int kNumBlocks = sizeof...(Blocks);
    double* row[kNum];
    for (int i = 0; i < kNum; ++i) row[i] = rv + i * stride;
    if (Inactive(parameters)) {
      for (int i = 0; i < kNum; ++i) residuals[i] = 0.0;
#pragma GCC unroll 8
      for (int k = 0; k < kNumBlocks; ++k) {
        const int f = first[k];
#pragma GCC unroll 4
        for (int a = 0; a < kSizes[k]; ++a) {
#pragma GCC unroll 4
          for (int i = 0; i < kNum; ++i) row[i][f - a] = 0.0;
        }
      }
      return true;
    }
    using Dims =
        typename ceres::SizedCostFunction<kNum, Blocks...>::ParameterDims;
    using JetT = ceres::Jet<double, Dims::kNumParameters>;
    JetT x[Dims::kNumParameters];
    std::array<JetT*, Dims::kNumParameterBlocks> unpacked =
        Dims::GetUnpackedParameters(x);
    JetT out[kNum];
    for (int i = 0; i < kNum; ++i) {
      out[i].a = ceres::kImpossibleValue;
      out[i].v.setConstant(ceres::kImpossibleValue);
    }
    ceres::internal::Make1stOrderPerturbations<
        typename Dims::Parameters>::Apply(parameters, x);
    if (!ceres::internal::VariadicEvaluate<Dims>(form_, unpacked.data(), out)) {
      return false;
    }
    for (int i = 0; i < kNum; ++i) residuals[i] = out[i].a;
    int j = 0;
#pragma GCC unroll 8
    for (int k = 0; k < kNumBlocks; ++k) {
      const int f = first[k];
#pragma GCC unroll 4
      for (int a = 0; a < kSizes[k]; ++a) {
#pragma GCC unroll 4
        for (int i = 0; i < kNum; ++i) row[i][f - a] = out[i].v[j + a];
      }
      j += kSizes[k];
    }
    return true;
  }

 private:
  // PenaltyForm::Inactive on Jets without derivatives holding the values.
  bool Inactive(double const* const* parameters) const {
    if (form_.NeverInactive()) return false;  // before the copies below
    using J = ceres::Jet<double, 0>;
    constexpr int kSizes[] = {Blocks...};
    J values[(Blocks + ...)];
    const J* blocks[sizeof...(Blocks)];
    int at = 0;
    for (size_t k = 0; k < sizeof...(Blocks); ++k) {
      blocks[k] = values + at;
      for (int j = 0; j < kSizes[k]; ++j) values[at++] = J(parameters[k][j]);
    }
    return form_.Inactive(blocks,
                          std::make_index_sequence<sizeof...(Blocks)>());
  }

  PenaltyForm<Constraint> form_;
};

// A Ceres autodiff cost function holding its functor by value:
// EvaluateAutoDiff on the functor held here, so the same Jets, one allocation
// fewer per block than AutoDiffCostFunction, which owns its functor through a
// pointer (docs/design.md, "Speed (issue 17)").
template <class Functor, int kNumResiduals, int... Ns>
class InlineAutoDiffCost final
    : public ceres::SizedCostFunction<kNumResiduals, Ns...> {
 public:
  explicit InlineAutoDiffCost(const Functor& functor) : functor_(functor) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    return EvaluateAutoDiff<kNumResiduals, Ns...>(functor_, parameters,
                                                  residuals, jacobians);
  }

 private:
  const Functor functor_;
};

// Autodiff cost function of a constraint in the penalty form; Blocks are the
// parameter block sizes in the order the functor takes them.
// Placed in spec.arena when it is given (its owner destroys it in place,
// teb/teb_problem.cc), on the heap otherwise.
template <class Constraint, int... Blocks>
ceres::CostFunction* MakePenaltyCost(
    const Constraint& c, const PenaltySpec<Constraint::kNumConstraints>& spec) {
  using Cost = PenaltyCost<Constraint, Blocks...>;
  static_assert(alignof(Cost) <= alignof(std::max_align_t));
  if (spec.arena == nullptr) return new Cost(c, spec);
  Cost* cost =
      new (spec.arena->Allocate(sizeof(Cost), alignof(Cost))) Cost(c, spec);
  spec.arena->NoteWindow(cost, cost);
  return cost;
}

template <class Constraint, int... Blocks>
ceres::CostFunction* MakeValueCost(const Constraint& c) {
  return new ceres::AutoDiffCostFunction<
      ValueForm<Constraint>, Constraint::kNumConstraints, Blocks...>(
      new ValueForm<Constraint>(c));
}

}  // namespace tebvs

#endif  // TEBVS_COSTS_CONSTRAINT_FORMS_H_
