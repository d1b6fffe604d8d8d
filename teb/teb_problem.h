// Assembling the TEB terms on a band into one ceres::Problem (internal to the
// library). One parameter block per pose (3) and per interval (1); the start
// and goal poses are held constant; zero-weight terms are skipped; each
// residual block is recorded with its term name so the final cost can be
// reported per term.
#ifndef TEBVS_TEB_TEB_PROBLEM_H_
#define TEBVS_TEB_TEB_PROBLEM_H_

#include <array>
#include <cstdint>
#include <deque>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ceres/cost_function.h"
#include "ceres/problem.h"
#include "collision/scene.h"
#include "core/band.h"
#include "core/families.h"
#include "core/footprint.h"
#include "core/problem.h"
#include "costs/cost_arena.h"
#include "costs/penalty_spec.h"
#include "teb/banded_lm.h"
#include "teb/dt_manifold.h"
#include "teb/split_state.h"

namespace tebvs {

// How dt >= dt_min is enforced (measured in bench/teb_bench.cc).
enum class DtLowerBound { kManifold, kParameterBound };

// The pose each via-point is attached to: the nearest pose other than start and
// goal; with `ordered`, searched from the pose after the previous via-point's.
// -1: not attached (a band of fewer than 3 poses).
std::vector<int> AttachViaPoints(const Band& band,
                                 const std::vector<Vec2>& via_points,
                                 bool ordered);

// What the obstacle terms need: the scene, the footprint, the obstacles
// associated with each pose and the poses' time stamps (moving obstacles are
// predicted there, fixed for the round as in teb_local_planner).
struct ObstacleTerms {
  const CollisionScene* scene = nullptr;
  const Footprint* footprint = nullptr;
  const std::vector<std::vector<int>>* association = nullptr;
  std::vector<double> stamps;
};

// Deletes a cost function, or only destroys it when it lives in a CostArena.
struct CostDeleter {
  bool in_place = false;
  void operator()(ceres::CostFunction* cost) const;
};
using CostPtr = std::unique_ptr<ceres::CostFunction, CostDeleter>;

// The storage a TebProblem's block lists live in, handed from a dropped
// problem to the next one (a plan rebuilds its problem 2-4 times): a problem
// built with it takes the vectors over (empty, their capacity kept) and gives
// them back, emptied, when it is destroyed.
struct TebProblemBuffers {
  // The constraint blocks' cost functions (PenaltySpec::arena), rewound when
  // the problem that placed them is destroyed.
  CostArena arena;
  std::vector<CostPtr> costs;
  // Taken by a living problem: a second problem built while it lives uses
  // the heap and vectors of its own (the arena is rewound when its user goes).
  bool in_use = false;
  std::vector<const char*> terms;
  std::vector<HeadingTrig> heading_trig;
  std::vector<BandResidualBlock> band_blocks;
};

class TebProblem {
 public:
  // The most residuals one block may have (the term table's constraints have
  // at most 7): a block's split components are marked in 64 bits.
  static constexpr int kMaxBlockResiduals = 64;
  // Builds the problem on `band`, whose pose and dt storage the problem points
  // into: the band must not be resized while the problem lives.
  // `via_attachment` from AttachViaPoints. With `split` (TEB-VS), the
  // components of split->families() are bound to that state (which forgets
  // any previous problem's components): it must outlive the problem.
  TebProblem(Band* band, const Problem& problem,
             const std::vector<int>& via_attachment,
             DtLowerBound dt_lower_bound,
             const ObstacleTerms* obstacles = nullptr,
             SplitState* split = nullptr, TebProblemBuffers* buffers = nullptr);
  ~TebProblem();
  TebProblem(const TebProblem&) = delete;
  TebProblem& operator=(const TebProblem&) = delete;

  // The same residual blocks as a ceres::Problem, for ceres::Solve (classic
  // rounds with solver.banded_solver off) and tests. Built on first use: the
  // banded solver, the ADMM coordinator and the final cost evaluate the blocks
  // directly, so a plan on the banded solver never builds one (its parameter
  // and residual block maps were about a tenth of a plan, docs/design.md
  // "Speed (issue 17)").
  ceres::Problem& problem();
  bool has_ceres_problem() const { return problem_ != nullptr; }
  // The term name of residual block `b` (assembly order).
  const char* block_term(int b) const { return terms_[b]; }
  // Multiplier of the obstacle weights (weight_adapt_factor^round); read at
  // evaluation time.
  double* obstacle_weight_scale() { return &obstacle_weight_scale_; }
  // Where the constraint blocks' cost functions go (null: the heap).
  CostArena* cost_arena() const {
    return buffers_ != nullptr ? &buffers_->arena : nullptr;
  }
  // Pose i's sin / cos cache, read by the functors of its terms.
  HeadingTrig* heading_trig(int i) { return &heading_trig_[i]; }
  // Final cost (Ceres 1/2 |r|^2) summed per term name.
  std::map<std::string, double> CostPerTerm();
  // The band's cost per term name (stats.cost), whatever TEB-VS's split
  // state: every block in its penalty form (classic TEB's pricing), the split
  // components without their penalty_epsilon margin. A band on a split
  // bound costs nothing for it, one beyond it pays the penalty for its excess;
  // neither rho nor the prices enter, so bands compare by their trajectories
  // however far their ADMM ramped rho (the class planner's selection).
  // Classic TEB: CostPerTerm().
  std::map<std::string, double> BandCostPerTerm();
  double TotalCost();
  int num_residual_blocks() const {
    return static_cast<int>(band_blocks_.size());
  }

  // TEB-VS: the split components (empty without a split state) and, at the
  // current state, g(x) of every split component with the cost F(x) of
  // everything else. With `jacobian`, also the rows of dg/dx of every split
  // component and the gradient of F, in the banded solver's ordering of the
  // unknowns. g comes from the split residuals (SplitState::
  // ToConstraintValues): requires the state to be active.
  const std::vector<SplitComponent>& split_components() const;
  SplitState* split_state() const { return split_; }  // null: classic
  // The scene the obstacle terms were built from (null: none).
  const CollisionScene* scene() const { return scene_; }
  void EvaluateSplit(std::vector<double>* g, double* objective,
                     SplitJacobian* jacobian = nullptr);
  // EvaluateSplit with `jacobian`, the blocks evaluated by `solver`'s
  // linearization (a solver of this problem, MakeBandedSolver or
  // ResetBandedSolver), which keeps it for its next Solve
  // (BandedLevenbergMarquardt::LinearizeAndKeep): the same g, F and Jacobian
  // bit for bit, and the next x-step's first linearization is not evaluated
  // again. When the solver cannot linearize (a block fails, a cost that is
  // not finite) it keeps nothing and this is EvaluateSplit.
  void EvaluateSplitKeeping(BandedLevenbergMarquardt* solver,
                            std::vector<double>* g, double* objective,
                            SplitJacobian* jacobian);
  // The same g and F from residuals already evaluated at the current state,
  // block after block in the order of the residual blocks (what
  // BandedLevenbergMarquardt::residuals_at_x() holds after a Solve). False,
  // and nothing written, when their count is not the blocks'.
  bool SplitFromResiduals(const std::vector<double>& residuals,
                          std::vector<double>* g, double* objective);

  // The same residual blocks for BandedLevenbergMarquardt, unknowns ordered
  // along the band: dt_k at 4k, pose i (1 <= i < n) at 4i - 3 .. 4i - 1; start
  // and goal held constant. Requires the manifold form of dt (kManifold).
  BandedLevenbergMarquardt MakeBandedSolver() const;
  // Makes `solver` what MakeBandedSolver() returns, in its own buffers.
  void ResetBandedSolver(BandedLevenbergMarquardt* solver) const;

  // Predicts every moving obstacle's shape at `stamps` (the band's time
  // stamps, one per pose) in place: the obstacle terms read the new shapes at
  // their next evaluation, no rebuild. False if there is nothing to predict.
  bool Repredict(const std::vector<double>& stamps);

 private:
  friend class TermBuilder;  // the term table adds the blocks (teb/terms.h)
  void Add(const char* term, ceres::CostFunction* cost,
           std::initializer_list<double*> blocks);
  // Binds the `n` components of the next residual block marked in `split` to
  // the split state; `family[i]` is component i's family.
  SplitBinding BindSplit(int n, const bool* split, const char* term,
                         bool equality, const int* family, int anchor_pose,
                         int obstacle);
  int OffsetOf(const double* block) const;
  ConvexShape* AddPrediction(int pose, int obstacle, const ConvexShape& shape);
  // Block b's m residuals r, the split components `split` from *next on:
  // theirs into g (*next advanced past them), 1/2 r_i^2 of the others added
  // to *f, in residual order (EvaluateSplit and SplitFromResiduals alike).
  // Returns the split residuals as bits (bit i: residual i; a block has at
  // most kMaxBlockResiduals).
  static uint64_t SplitBlock(const std::vector<SplitComponent>& split, int b,
                             const double* r, int m, size_t* next,
                             std::vector<double>* g, double* f);
  // Adds block `blk`'s share to `out`: J^T r of its unsplit components to the
  // objective gradient, the rows of split components first .. end - 1.
  // Sizes and clears `jacobian` for an evaluation (its fold mode kept).
  void StartJacobian(SplitJacobian* jacobian) const;
  // `jac` holds the block's Jacobian parameter block after parameter block
  // (m x size rows each, held blocks' rows unread).
  void AccumulateJacobian(const BandResidualBlock& blk, const double* r,
                          const double* jac, uint64_t is_split, size_t first,
                          size_t end, SplitJacobian* out) const;

  std::unique_ptr<DtLowerBoundManifold> dt_manifold_;  // outlives problem_
  // Moving obstacles' predictions the obstacle terms read (stable addresses).
  struct Prediction {
    int pose, obstacle;
    ConvexShape shape;
  };
  std::deque<Prediction> predictions_;
  const CollisionScene* scene_ = nullptr;
  double obstacle_weight_scale_ = 1.0;
  // The cost functions, owned here (the ceres::Problem, if built, does not
  // own them; declared before it, so it goes first).
  std::vector<CostPtr> costs_;
  std::unique_ptr<ceres::Problem> problem_;  // null until problem()
  // Term name of each residual block, in the order of band_blocks_.
  std::vector<const char*> terms_;
  // One per pose (sized before the terms are added; never resized).
  std::vector<HeadingTrig> heading_trig_;
  std::vector<BandResidualBlock> band_blocks_;
  // What problem() needs to set up the parameter blocks.
  std::vector<Pose2>* poses_ = nullptr;
  std::vector<double>* dts_ = nullptr;
  double dt_min_ = 0.0;
  SplitState* split_ = nullptr;           // TEB-VS's state (admm/), not owned
  TebProblemBuffers* buffers_ = nullptr;  // given back on destruction
  const double* first_pose_ =
      nullptr;  // poses and dts are contiguous in the band
  const double* first_dt_ = nullptr;
  int num_intervals_ = 0;
  // SplitFromResiduals's view of the residual vector, made at its first call
  // on this problem's components (split_->generation()): the residual count,
  // each split component's index in it (those its blocks' residuals give g
  // to), the other residuals' indices in order (the objective's terms).
  int64_t split_layout_for_ = -1;
  size_t split_layout_total_ = 0;
  std::vector<size_t> split_at_, objective_at_;
};

}  // namespace tebvs

#endif  // TEBVS_TEB_TEB_PROBLEM_H_
