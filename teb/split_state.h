// TEB-VS's split state (internal to the library): the slacks, multipliers and
// penalty parameters the split residual blocks read. An instance belongs to
// the ADMM coordinator (admm/), which owns and updates every value in it; a
// TebProblem built with it only binds its residual blocks to it (each block
// reads its components' slack, multiplier and penalty through pointers fixed
// when the block is added) and holds no ADMM state of its own.
#ifndef TEBVS_TEB_SPLIT_STATE_H_
#define TEBVS_TEB_SPLIT_STATE_H_

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "core/families.h"
#include "core/options.h"

namespace tebvs {

// Which families take the split (augmented-Lagrangian) form: admm.split by
// name; the preset "paper" splits the velocity limits (linear and angular: the
// paper's velocity edge); neither given: all families.
std::array<bool, kNumFamilies> SplitFamilies(const AdmmOptions& admm);

// The state pointers a split residual block reads (SplitState::Bind).
struct SplitBinding {
  double* slack = nullptr;  // null: the slack is minimized with x
  double* multiplier = nullptr;
  const double* rho = nullptr;      // rho, or gamma for an equality
  const bool* active = nullptr;     // false: the block's penalty form
  const bool* no_margin = nullptr;  // with active false: without epsilon
};

// One split constraint component and where its state lives.
struct SplitComponent {
  Family family;
  bool equality;       // uses gamma and no slack
  const char* term;    // the term it belongs to
  int anchor_pose;     // first pose of its residual block (for carrying state
                       // over)
  int component;       // index within the residual block
  int obstacle;        // scene obstacle index, or -1
  int block;           // residual block index
  double* slack;       // v (inequalities), read by the residual
  double* multiplier;  // eta or zeta, read by the residual
};

// The first-order data of TEB-VS's stopping test (admm/): row k of J_g is
// entries[row_start[k] .. row_start[k + 1]) as (unknown, dg_k/dx) pairs;
// objective_gradient is dF/dx over the unknowns (num_unknowns of them).
struct SplitJacobian {
  std::vector<double> objective_gradient;
  std::vector<int> row_start;
  std::vector<std::pair<int, double>> entries;
  // Folded (TEB-VS's dual test, admm/): with `fold` set by the caller, with
  // fold_dv holding one weight per split component, the rows are not stored
  // (row_start and entries stay empty). Each entry of row k, scaled as
  // SplitState::ToConstraintValues scales it, is instead added, in the order
  // `entries` would hold it, times component k's multiplier to jt_eta
  // (inequalities) or jt_zeta (equalities) and times fold_dv[k] to jt_dv
  // (each num_unknowns long): MeasureDual's sums, without the list.
  bool fold = false;
  std::vector<double> fold_dv;
  std::vector<double> jt_eta, jt_zeta, jt_dv;
};

class SplitState {
 public:
  SplitState() = default;
  SplitState(const SplitState&) = delete;  // bound blocks point into it
  SplitState& operator=(const SplitState&) = delete;

  // The families to split and the initial penalties of a plan; forgets the
  // components (rebind a problem after this).
  void Configure(const std::array<bool, kNumFamilies>& families,
                 const AdmmOptions& admm);
  const std::array<bool, kNumFamilies>& families() const { return families_; }

  // Penalties the split residuals read at evaluation time.
  double rho = AdmmOptions().rho;
  double gamma = AdmmOptions().gamma;
  // False: the split components evaluate their penalty form, as classic TEB
  // (TEB-VS's classic phase), so the switch to split rounds needs no rebuild.
  bool active = true;
  // With active false: the split components' penalty form drops its
  // penalty_epsilon margin, pricing only their excess beyond the bound (how
  // TebProblem::BandCostPerTerm prices a TEB-VS band for stats.cost).
  bool no_margin = false;

  // For TebProblem's constructor: forgets the previous problem's components
  // (their storage with them) and counts a new binding.
  void BeginProblem();
  // Gives the `n` components of residual block `block` marked in `split`
  // state storage (slacks 0, multipliers 0) and records them; `family[i]` is
  // component i's family.
  SplitBinding Bind(int n, const bool* split, const char* term, bool equality,
                    const int* family, int anchor_pose, int obstacle,
                    int block);
  const std::vector<SplitComponent>& components() const { return components_; }
  bool joint_slack() const { return joint_slack_; }
  // Incremented by BeginProblem: tells the coordinator a problem is new.
  int64_t generation() const { return generation_; }

  // The constraint values from the split components' residuals `r` (in
  // components() order, as their augmented-Lagrangian form evaluated them at
  // the current state), in place: g = r / sqrt(rho) - eta / rho - v,
  // c = r / sqrt(gamma) - zeta / gamma. With `rows` (J_g's entries, from the
  // residuals' Jacobian rows) the rows are divided by the same sqrt(rho).
  // Under joint_slack an inequality whose residual is 0 (g <= -eta / rho)
  // reports g = -eta / rho and a zero row: its slack took the rest in the
  // x-step.
  void ToConstraintValues(std::vector<double>* r,
                          SplitJacobian* rows = nullptr) const;

 private:
  std::array<bool, kNumFamilies> families_{};
  bool joint_slack_ = false;
  int64_t generation_ = 0;
  // Per block: its slacks and multipliers, 2 n doubles in a chunk of
  // storage_ (never moved: the blocks point into it). The chunks are kept
  // across problems (BeginProblem rewinds them): no allocation per block.
  struct Chunk {
    std::unique_ptr<double[]> data;
    size_t size = 0;
  };
  static constexpr size_t kChunkSize = 1024;  // doubles
  std::vector<Chunk> storage_;
  size_t chunk_ = 0;  // the chunk in use
  size_t used_ = 0;   // doubles of it handed out
  std::vector<SplitComponent> components_;
};

}  // namespace tebvs

#endif  // TEBVS_TEB_SPLIT_STATE_H_
