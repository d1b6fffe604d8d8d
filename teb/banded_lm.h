// Levenberg-Marquardt on the band's own structure. Ceres's general sparse
// machinery (block Jacobian writer, J^T J outer products, CHOLMOD) costs about
// 0.2 ms per iteration on a 60-pose band, 90% of a plan; the autodiff functors
// are 5%. With the unknowns ordered along the band (dt_0, pose_1, dt_1, pose_2,
// ...), every residual touches at most 11 consecutive unknowns, so J^T J is a
// band matrix of half-bandwidth <= 10 and one damped Gauss-Newton step is a
// banded Cholesky: O(n * 10^2) flops, microseconds.
//
// The iteration copies Ceres's Levenberg-Marquardt so that both give the same
// steps: Jacobi column scaling s_j = 1 / (1 + |J_j|), damping diag clamp(s_j^2
// H_jj, min_lm_diagonal, 1e32) / (s_j^2 radius), step acceptance when the
// actual / predicted decrease > 1e-3, radius update radius /= max(1/3, 1 - (2
// rho - 1)^3) on success and radius /= nu, nu *= 2 on failure, and the stopping
// tolerances (function 1e-6, gradient 1e-10, parameter 1e-8). Interval blocks
// are updated through DtLowerBoundManifold::Plus, so dt > dt_min holds.
#ifndef TEBVS_TEB_BANDED_LM_H_
#define TEBVS_TEB_BANDED_LM_H_

#include <array>
#include <vector>

#include "core/result.h"

namespace ceres {
class CostFunction;
}

namespace tebvs {

class DtLowerBoundManifold;
class WindowJacobianCost;

// One residual block: its cost function and, per parameter block, where its
// values live and where its unknowns start in the band ordering (-1: held
// constant).
struct BandResidualBlock {
  static constexpr int kMaxBlocks = 5;
  const ceres::CostFunction* cost = nullptr;
  // `cost` itself, when it can write its Jacobian in the window layout
  // (costs/window_jacobian.h); null: Ceres's layout, copied.
  const WindowJacobianCost* window = nullptr;
  int num_blocks = 0;
  std::array<double*, kMaxBlocks> values{};
  std::array<int, kMaxBlocks> offset{};
  std::array<int, kMaxBlocks> size{};
};

struct BandedLmOptions {
  // Iterations in g2o's sense (teb_local_planner's no_inner_iterations): an
  // iteration ends with an accepted step; up to max_trials_per_iteration
  // rejected steps (damping raised each time) are part of it, as in g2o's
  // OptimizationAlgorithmLevenberg. Ceres counts every trial.
  int max_iterations = 5;
  int max_trials_per_iteration = 10;
  double initial_trust_region_radius = 1.0;
  double min_lm_diagonal = 0.1;
  double max_time_seconds = 0.0;  // 0: unlimited
  double function_tolerance =
      1e-6;  // stop when a step lowers the cost by less (relative)
  double gradient_tolerance = 1e-10;    // stop at max |J^T r| below this
  double parameter_tolerance = 1e-8;    // stop at |step| <= this (|x| + this)
  double min_relative_decrease = 1e-3;  // accept a step above this ratio
};

struct BandedLmSummary {
  enum class Termination { kConvergence, kNoConvergence, kFailure };
  Termination termination = Termination::kNoConvergence;
  int iterations =
      0;  // successful + unsuccessful steps (trials), as Ceres counts them
  int successful_steps = 0;  // g2o's iterations
  double initial_cost = 0.0;
  double final_cost = 0.0;
  bool time_limit = false;
  double final_trust_region_radius = 0.0;  // to continue where this solve ended
  std::vector<SolverIteration> history;    // one row per trial (round 0)
};

class BandedLevenbergMarquardt {
 public:
  // `num_unknowns` is the length of the band ordering; `dt_offsets` marks which
  // unknowns are intervals (updated through `dt_manifold`), the rest are pose
  // coordinates (plain +).
  BandedLevenbergMarquardt(std::vector<BandResidualBlock> blocks,
                           int num_unknowns, std::vector<bool> is_dt,
                           const DtLowerBoundManifold* dt_manifold);

  // Makes this the solver a new one of these arguments would be, keeping the
  // capacity of its buffers (a plan rebuilds its problem at every resize).
  void Reset(const std::vector<BandResidualBlock>& blocks, int num_unknowns,
             const std::vector<bool>& is_dt,
             const DtLowerBoundManifold* dt_manifold);

  BandedLmSummary Solve(const BandedLmOptions& options);
  // Half-bandwidth of J^T J in this ordering.
  int bandwidth() const { return bandwidth_; }
  // Cost 1/2 |r|^2 at the current values.
  double Cost();
  // J^T J (lower band: band[i * (bandwidth() + 1) + (i - j)], j <= i) and
  // J^T r at the current values, as an iteration forms them (tests).
  bool LinearizeAt(std::vector<double>* band, std::vector<double>* gradient);
  // The residuals at the current values, block after block (each block's
  // num_residuals() in the order of the blocks given), as the last Solve's
  // last accepted step evaluated them. Null when that Solve accepted no step,
  // before a Solve and after Reset. Valid until anything the blocks read
  // changes (the values, a multiplier, a slack, a prediction): TEB-VS reads
  // g(x) from them right after an x-step instead of evaluating the blocks
  // again.
  const std::vector<double>* residuals_at_x() const {
    return at_x_valid_ ? &at_x_ : nullptr;
  }
  // Whether J^T J is summed four entries at a time (AVX; the same band bit
  // for bit). On where the CPU has AVX; tests turn it off. Reset (and
  // construction) set it back to that default.
  bool wide_kernels() const { return wide_; }
  void set_wide_kernels(bool on) { wide_ = on && wide_available_; }
  // Whether the common block layouts take their Jacobian straight in the
  // window layout from blocks that offer it (BandResidualBlock::window; the
  // same band bit for bit). On by default; tests turn it off. Reset (and
  // construction) set it back to on.
  void set_window_jacobians(bool on) { window_jacobians_ = on; }
  // How many blocks a linearization without a sink evaluates that way.
  int window_blocks() const;

  // Receives each residual block's residuals and Jacobian as a linearization
  // evaluates them: block b (in the order of the blocks given), its
  // num_residuals() residuals r and its Jacobian, parameter block after
  // parameter block (num_residuals() x size rows each, row-major; a held
  // block's rows are left as they were).
  class BlockSink {
   public:
    virtual void Block(size_t b, const double* r, const double* jacobian) = 0;

   protected:
    ~BlockSink() = default;
  };
  // Linearizes at the current values, passing every block to `sink`, and
  // keeps the linearization for the next Solve, which then starts from it
  // instead of evaluating the blocks again (TEB-VS: the dual test's Jacobian
  // at x and the next x-step's first linearization evaluate the same blocks
  // at the same state). The caller drops it (DropLinearization) when
  // anything the blocks read changes before that Solve; Reset and any Solve
  // drop it too. False (nothing kept) when a block fails to evaluate or the
  // cost is not finite; the sink has then seen only part of the blocks.
  bool LinearizeAndKeep(BlockSink* sink);
  void DropLinearization() { kept_ = false; }
  bool has_kept_linearization() const { return kept_; }

 private:
  // Fills h_ (band), g_, cost; passes each block to `sink` if not null.
  bool Linearize(double* cost, BlockSink* sink = nullptr);
  bool EvaluateCost(double* cost);
  void Gather(std::vector<double>* x) const;
  void Scatter(const std::vector<double>& x);
  // The state of one Solve: the iterate, the trust region and the scratch,
  // sized once by the constructor and reused by every Solve.
  struct LmState {
    double radius = 0.0;
    double nu = 2.0;
    double cost = 0.0;
    bool need_linearize = false;
    int trials = 0;  // rejected steps since the last accepted one
    std::vector<double> x, x_new, step, band, rhs;
  };
  // Where a block's Jacobian lands: its unknowns lie in the window [lo, lo +
  // span) of the band ordering; used[c] (c < span) says whether column lo + c
  // is one of them (a held pose leaves a gap).
  struct Window {
    int lo = 0;
    int span = 0;
    int used = 0;  // offset into window_used_
    bool gaps = false;
    bool overlap = false;  // two blocks on one unknown: the general path
    // The band's common block layouts (teb/banded_lm.cc, kShapes): an
    // acceleration, velocity or obstacle block inside the band; -1: none.
    int shape = -1;
  };
  // The steps of Solve (teb/banded_lm.cc).
  struct StepModel;
  void Setup(int num_unknowns, const std::vector<bool>& is_dt,
             const DtLowerBoundManifold* dt_manifold);
  void MakeWindows();
  // Whether Linearize without a sink takes block b's Jacobian in the window
  // layout (BandResidualBlock::window).
  bool WindowPath(size_t b) const;
  // Adds block b's J^T J (lower band) and J^T r from its Jacobian `jac`.
  void Accumulate(size_t b, double* const* jac);
  void AccumulateGeneral(const BandResidualBlock& blk, double* const* jac);
  // One trial: relinearize, test the gradient, solve the damped system, take
  // the step and accept or reject it. False: stop.
  bool Trial(const BandedLmOptions& options, LmState* state,
             BandedLmSummary* summary);
  // max |g_i|.
  double MaxGradient() const;
  // band = H + diag(damping at the state's radius), rhs = -g.
  void BuildDampedSystem(double min_lm_diagonal, LmState* state) const;
  // g^T d, d^T H d, |d|^2 and |x|^2 for the state's step d.
  StepModel ModelStep(const LmState& state) const;
  // x_new = x (+) step, scattered into the blocks' values.
  void ApplyStep(LmState* state);
  // The gain ratio test at x_new and the trust-region update. False: stop.
  bool AcceptOrReject(const BandedLmOptions& options, double predicted,
                      SolverIteration* record, LmState* state,
                      BandedLmSummary* summary);

  std::vector<BandResidualBlock> blocks_;
  int n_ = 0;
  std::vector<bool> is_dt_;
  std::vector<double*> value_of_;  // unknown -> its storage
  // Storage for unknowns no residual block reads (e.g. a dT when every term on
  // it has weight 0): they have no gradient and stay where they are.
  std::vector<double> unread_;
  const DtLowerBoundManifold* dt_manifold_ = nullptr;
  int bandwidth_ = 0;
  int max_residuals_ = 0;
  std::vector<double>
      h_;  // lower band of J^T J: h_[i * (w + 1) + (i - j)], j in [i - w, i]
  std::vector<double> g_;  // J^T r
  std::vector<double> residuals_, jacobian_storage_;
  // Every block's residuals at x (at_x_) and at the trial point (at_new_),
  // block after block; swapped when a step is accepted.
  std::vector<double> at_x_, at_new_;
  bool at_x_valid_ = false;
  // LinearizeAndKeep's linearization (h_, g_ and its cost) is valid for the
  // next Solve.
  bool kept_ = false;
  double kept_cost_ = 0.0;
  bool wide_ = false;              // see wide_kernels()
  bool wide_available_ = false;    // the CPU has AVX
  bool window_jacobians_ = true;   // see set_window_jacobians()
  std::vector<Window> windows_;    // one per block
  std::vector<char> window_used_;  // the windows' used[] flags
  // A block's Jacobian by window column, or (no gaps) by reversed window
  // column in rows of window_stride_ (teb/banded_lm.cc).
  std::vector<double> window_jac_;
  int window_stride_ = 0;
  LmState state_;
};

// Cholesky of a symmetric positive definite band matrix (lower band as above,
// half-bandwidth w) and solve of A x = b in place. Returns false if A is not
// positive definite (b is then left part-solved). Allocates nothing for w <=
// 64. Hand-written: faster than
// LAPACK's dpbtrf/dpbtrs at the band's w = 10 (docs/design.md, "Speed").
bool SolveBandedCholesky(int n, int w, double* band, double* b);
bool SolveBandedCholesky(int n, int w, std::vector<double>* band,
                         std::vector<double>* b);

}  // namespace tebvs

#endif  // TEBVS_TEB_BANDED_LM_H_
