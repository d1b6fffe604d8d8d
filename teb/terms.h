// The term table (internal to the library): one row per TEB term, the only
// place that knows which functor goes on which blocks with which weights,
// epsilons and families. Two loops read it:
//   - assembly (TebProblem): each constraint block enters the Ceres problem in
//     its penalty or split form, each objective block as it is;
//   - violations (ComputeViolations, teb/violations.h): the same functors,
//     called with doubles on the returned band, give the largest excess per
//     family: one g(x) per constraint in the whole code base.
// Adding a constraint: its functor file in costs/, a family row in
// core/families.h (TEBVS_EXTRA), a Visit function and a row here, its options
// (core/options.h, core/parameters.cc): docs/design.md, "Adding a constraint".
#ifndef TEBVS_TEB_TERMS_H_
#define TEBVS_TEB_TERMS_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "core/band.h"
#include "core/families.h"
#include "core/geometry.h"
#include "core/problem.h"
#include "core/result.h"
#include "costs/penalty_spec.h"

namespace ceres {
class CostFunction;
}

namespace tebvs {

class TebProblem;
struct ObstacleTerms;

// A block's term: `cost` names it in stats.cost, `state` identifies its split
// state when TEB-VS carries it to a rebuilt problem (the acceleration term's
// start, middle and goal blocks share a cost name, not their state).
struct TermKey {
  TermKey(const char* name) : cost(name), state(name) {}  // NOLINT: implicit
  TermKey(const char* cost_name, const char* state_name)
      : cost(cost_name), state(state_name) {}
  const char* cost;
  const char* state;
};

// What a term row sees: the band, the problem and, when assembling, the
// problem being built.
class TermBuilder {
 public:
  // Assembly into `teb` (its constructor calls this).
  TermBuilder(TebProblem* teb, Band* band, const Problem& problem,
              const ObstacleTerms* obstacles,
              const std::array<bool, kNumFamilies>* split,
              const std::vector<int>* via_attachment);
  // Violations of `band` into `out` (the band is only read).
  TermBuilder(const Band& band, const Problem& problem, Violations* out);

  const Problem& problem() const { return problem_; }
  const RobotOptions& robot() const { return problem_.config.robot; }
  const OptimizationOptions& weights() const {
    return problem_.config.optimization;
  }
  double eps() const { return problem_.config.optimization.penalty_epsilon; }
  int num_intervals() const { return band_->num_intervals(); }
  double* pose(int i) { return band_->poses()[i].data(); }
  double* dt(int i) { return &band_->dts()[i]; }
  bool assembling() const { return teb_ != nullptr; }
  bool Splits(Family f) const {
    return split_ != nullptr && (*split_)[static_cast<int>(f)];
  }
  // Whether a constraint term is visited: always for violations (a limit is
  // reported whatever its weight), when assembling only if it is weighted or
  // one of `families` is split.
  bool On(bool weighted, std::initializer_list<Family> families) const;
  const ObstacleTerms* obstacles() const { return obstacles_; }
  const std::vector<int>& via_attachment() const { return *via_; }
  double* obstacle_weight_scale();
  // Pose i's sin / cos cache for the functors (assembly only; null
  // otherwise: violations compute them).
  HeadingTrig* Trig(int i);
  // Storage for moving obstacle k's shape predicted at pose i's stamp `t`
  // (assembly only), updated by TebProblem::Repredict.
  const ConvexShape* Prediction(int i, int k, double t);

  // One residual block of constraint `c` on `blocks`: component i belongs to
  // family[i] (-1: none, e.g. the inflation buffer). `make` builds its cost
  // function from the spec (assembly only); `anchor` is the first pose of the
  // block, `obstacle` the scene obstacle or -1.
  template <class C, class Make, class... B>
  void Constraint(TermKey term, const C& c, Make make,
                  const PenaltySpec<C::kNumConstraints>& spec,
                  const std::array<int, C::kNumConstraints>& family, int anchor,
                  int obstacle, B*... blocks) {
    constexpr int N = C::kNumConstraints;
    if (!assembling()) {
      double g[N];
      if (!c(blocks..., g)) return;
      for (int i = 0; i < N; ++i) {
        if (family[i] < 0) continue;
        double* slot = ViolationSlot(out_, static_cast<Family>(family[i]));
        if (slot == nullptr) continue;
        *slot = std::max(*slot, C::kIsEquality ? std::abs(g[i]) : g[i]);
      }
      return;
    }
    AddBlock(term.cost,
             make(BindSplit<N>(spec, term.state, C::kIsEquality, family, anchor,
                               obstacle)),
             {blocks...});
  }
  // An objective block (assembly only; `make` is not called otherwise).
  template <class Make>
  void Objective(const char* term, Make make,
                 std::initializer_list<double*> blocks) {
    if (assembling()) AddBlock(term, make(), blocks);
  }

 private:
  template <int N>
  PenaltySpec<N> BindSplit(const PenaltySpec<N>& spec, const char* term,
                           bool equality, const std::array<int, N>& family,
                           int anchor, int obstacle);
  void AddBlock(const char* term, ceres::CostFunction* cost,
                std::initializer_list<double*> blocks);

  TebProblem* teb_ = nullptr;
  Band* band_;
  const Problem& problem_;
  const ObstacleTerms* obstacles_ = nullptr;
  const std::array<bool, kNumFamilies>* split_ = nullptr;
  const std::vector<int>* via_ = nullptr;
  Violations* out_ = nullptr;
};

// A row of the term table.
struct TermRow {
  const char* name;  // the term's name in stats.cost
  void (*visit)(TermBuilder& b);
};
// The table, in assembly order (the order of the residual blocks).
const std::vector<TermRow>& TermTable();
// Visits every row.
void VisitTerms(TermBuilder& b);

}  // namespace tebvs

#endif  // TEBVS_TEB_TERMS_H_
