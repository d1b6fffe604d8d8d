// The problem on a band: parameter blocks, the residual blocks the term table
// (teb/terms.cc) adds, the split state TEB-VS binds to them.
#include "teb/teb_problem.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>

#include "Eigen/Core"
#include "ceres/cost_function.h"
#include "teb/terms.h"

namespace tebvs {

std::vector<int> AttachViaPoints(const Band& band,
                                 const std::vector<Vec2>& via_points,
                                 bool ordered) {
  std::vector<int> out(via_points.size(), -1);
  const int n = band.num_poses();
  if (n < 3) return out;
  int from = 1;
  for (size_t k = 0; k < via_points.size(); ++k) {
    if (from > n - 2) break;
    double best = std::numeric_limits<double>::infinity();
    for (int i = from; i <= n - 2; ++i) {
      const double d = std::hypot(band.pose(i).x() - via_points[k].x,
                                  band.pose(i).y() - via_points[k].y);
      if (d < best) {
        best = d;
        out[k] = i;
      }
    }
    if (ordered) from = out[k] + 1;
  }
  return out;
}

SplitBinding TebProblem::BindSplit(int n, const bool* split, const char* term,
                                   bool equality, const int* family,
                                   int anchor_pose, int obstacle) {
  return split_->Bind(n, split, term, equality, family, anchor_pose, obstacle,
                      static_cast<int>(band_blocks_.size()));
}

const std::vector<SplitComponent>& TebProblem::split_components() const {
  static const std::vector<SplitComponent> kNone;
  return split_ != nullptr ? split_->components() : kNone;
}

namespace {

// Evaluates one block, with the Jacobian of every parameter block the band
// solves for when `jac` is not null (row-major, m x size[k] each).
bool EvaluateBlock(const BandResidualBlock& blk, double* r,
                   std::vector<double>* jac) {
  if (jac == nullptr) return blk.cost->Evaluate(blk.values.data(), r, nullptr);
  const int m = blk.cost->num_residuals();
  std::array<double*, BandResidualBlock::kMaxBlocks> rows{};
  int total = 0;
  for (int k = 0; k < blk.num_blocks; ++k) total += m * blk.size[k];
  jac->resize(total);
  for (int k = 0, at = 0; k < blk.num_blocks; at += m * blk.size[k], ++k) {
    rows[k] = blk.offset[k] < 0 ? nullptr : jac->data() + at;
  }
  return blk.cost->Evaluate(blk.values.data(), r, rows.data());
}

}  // namespace

uint64_t TebProblem::SplitBlock(const std::vector<SplitComponent>& split, int b,
                                const double* r, int m, size_t* next,
                                std::vector<double>* g, double* f) {
  uint64_t is_split = 0;
  for (; *next < split.size() && split[*next].block == b; ++*next) {
    const SplitComponent& c = split[*next];
    (*g)[*next] = r[c.component];  // its residual; g below
    is_split |= uint64_t{1} << c.component;
  }
  for (int i = 0; i < m; ++i) {
    if (!(is_split >> i & 1)) *f += 0.5 * r[i] * r[i];
  }
  return is_split;
}

void TebProblem::EvaluateSplit(std::vector<double>* g, double* objective,
                               SplitJacobian* jacobian) {
  const std::vector<SplitComponent>& split = split_components();
  g->assign(split.size(), 0.0);
  std::vector<double> r, jac;
  if (jacobian != nullptr) StartJacobian(jacobian);
  double f = 0.0;
  size_t next = 0;  // split_ is ordered by block
  for (int b = 0; b < static_cast<int>(band_blocks_.size()); ++b) {
    const BandResidualBlock& blk = band_blocks_[b];
    r.resize(blk.cost->num_residuals());
    EvaluateBlock(blk, r.data(), jacobian ? &jac : nullptr);
    const size_t first = next;
    const uint64_t is_split = SplitBlock(
        split, b, r.data(), static_cast<int>(r.size()), &next, g, &f);
    if (jacobian != nullptr) {
      AccumulateJacobian(blk, r.data(), jac.data(), is_split, first, next,
                         jacobian);
    }
  }
  if (split_ != nullptr)
    split_->ToConstraintValues(
        g, jacobian != nullptr && !jacobian->fold ? jacobian : nullptr);
  *objective = f;
}

void TebProblem::StartJacobian(SplitJacobian* jacobian) const {
  const size_t n = std::max(0, 4 * num_intervals_ - 3);
  jacobian->objective_gradient.assign(n, 0.0);
  jacobian->entries.clear();
  if (jacobian->fold) {
    jacobian->row_start.clear();
    jacobian->jt_eta.assign(n, 0.0);
    jacobian->jt_zeta.assign(n, 0.0);
    jacobian->jt_dv.assign(n, 0.0);
  } else {
    jacobian->row_start.assign(1, 0);
  }
}

void TebProblem::EvaluateSplitKeeping(BandedLevenbergMarquardt* solver,
                                      std::vector<double>* g, double* objective,
                                      SplitJacobian* jacobian) {
  // EvaluateSplit's loop body, on the blocks as the linearization evaluates
  // them (with their Jacobians, as EvaluateSplit with `jacobian` does).
  struct Sink : BandedLevenbergMarquardt::BlockSink {
    TebProblem* problem;
    std::vector<double>* g;
    SplitJacobian* jacobian;
    double f = 0.0;
    size_t next = 0;
    void Block(size_t b, const double* r, const double* jac) override {
      const BandResidualBlock& blk = problem->band_blocks_[b];
      const std::vector<SplitComponent>& split = problem->split_components();
      const size_t first = next;
      const uint64_t is_split =
          SplitBlock(split, static_cast<int>(b), r, blk.cost->num_residuals(),
                     &next, g, &f);
      problem->AccumulateJacobian(blk, r, jac, is_split, first, next, jacobian);
    }
  } sink;
  sink.problem = this;
  sink.g = g;
  sink.jacobian = jacobian;
  g->assign(split_components().size(), 0.0);
  StartJacobian(jacobian);
  if (!solver->LinearizeAndKeep(&sink)) {
    EvaluateSplit(g, objective, jacobian);
    return;
  }
  if (split_ != nullptr)
    split_->ToConstraintValues(g, jacobian->fold ? nullptr : jacobian);
  *objective = sink.f;
}

bool TebProblem::SplitFromResiduals(const std::vector<double>& all,
                                    std::vector<double>* g, double* objective) {
  const std::vector<SplitComponent>& split = split_components();
  // Where SplitBlock finds the components' residuals and the objective's,
  // once per problem: then g and F are the same copies and the same sum in
  // the same order as block after block through SplitBlock.
  const int64_t generation = split_ != nullptr ? split_->generation() : -2;
  if (split_layout_for_ != generation) {
    size_t total = 0;
    for (const BandResidualBlock& blk : band_blocks_)
      total += blk.cost->num_residuals();
    split_at_.clear();
    objective_at_.clear();
    split_at_.reserve(split.size());
    objective_at_.reserve(total - std::min(total, split.size()));
    size_t next = 0, at = 0;
    for (int b = 0; b < static_cast<int>(band_blocks_.size()); ++b) {
      const int m = band_blocks_[b].cost->num_residuals();
      uint64_t is_split = 0;
      for (; next < split.size() && split[next].block == b; ++next) {
        split_at_.push_back(at + split[next].component);
        is_split |= uint64_t{1} << split[next].component;
      }
      for (int i = 0; i < m; ++i) {
        if (!(is_split >> i & 1)) objective_at_.push_back(at + i);
      }
      at += m;
    }
    split_layout_total_ = at;
    split_layout_for_ = generation;
  }
  if (split_layout_total_ != all.size()) return false;
  g->assign(split.size(), 0.0);
  for (size_t k = 0; k < split_at_.size(); ++k) (*g)[k] = all[split_at_[k]];
  double f = 0.0;
  for (const size_t i : objective_at_) f += 0.5 * all[i] * all[i];
  if (split_ != nullptr) split_->ToConstraintValues(g, nullptr);
  *objective = f;
  return true;
}

void TebProblem::AccumulateJacobian(const BandResidualBlock& blk,
                                    const double* r, const double* jac,
                                    uint64_t is_split, size_t first, size_t end,
                                    SplitJacobian* out) const {
  const int m = blk.cost->num_residuals();
  for (int k = 0, at = 0; k < blk.num_blocks; at += m * blk.size[k], ++k) {
    if (blk.offset[k] < 0) continue;
    for (int i = 0; i < m; ++i) {
      if (is_split >> i & 1) continue;
      for (int j = 0; j < blk.size[k]; ++j) {
        out->objective_gradient[blk.offset[k] + j] +=
            r[i] * jac[at + i * blk.size[k] + j];
      }
    }
  }
  const std::vector<SplitComponent>& split = split_components();
  if (out->fold) {
    // Row c scaled as ToConstraintValues scales it (unscaled without a
    // split state, which then scales nothing), summed as MeasureDual sums
    // the stored rows: component by component, entry by entry.
    const double sqrt_rho = split_ != nullptr ? std::sqrt(split_->rho) : 1.0;
    const double sqrt_gamma =
        split_ != nullptr ? std::sqrt(split_->gamma) : 1.0;
    const bool joint = split_ != nullptr && split_->joint_slack();
    for (size_t c = first; c < end; ++c) {
      const SplitComponent& sc = split[c];
      const int i = sc.component;
      const double root = sc.equality ? sqrt_gamma : sqrt_rho;
      const bool zero_row = !sc.equality && joint && r[i] <= 0.0;
      std::vector<double>& to = sc.equality ? out->jt_zeta : out->jt_eta;
      const double mu = *sc.multiplier, dv = out->fold_dv[c];
      for (int k = 0, at = 0; k < blk.num_blocks; at += m * blk.size[k], ++k) {
        if (blk.offset[k] < 0) continue;
        for (int j = 0; j < blk.size[k]; ++j) {
          const double d = jac[at + i * blk.size[k] + j];
          const double value =
              split_ == nullptr ? d : (zero_row ? 0.0 : d / root);
          const int u = blk.offset[k] + j;
          to[u] += mu * value;
          out->jt_dv[u] += dv * value;
        }
      }
    }
    return;
  }
  for (size_t c = first; c < end; ++c) {
    const int i = split[c].component;
    for (int k = 0, at = 0; k < blk.num_blocks; at += m * blk.size[k], ++k) {
      if (blk.offset[k] < 0) continue;
      for (int j = 0; j < blk.size[k]; ++j) {
        out->entries.emplace_back(blk.offset[k] + j,
                                  jac[at + i * blk.size[k] + j]);
      }
    }
    out->row_start.push_back(static_cast<int>(out->entries.size()));
  }
}

ConvexShape* TebProblem::AddPrediction(int pose, int obstacle,
                                       const ConvexShape& shape) {
  predictions_.push_back({pose, obstacle, shape});
  return &predictions_.back().shape;
}

bool TebProblem::Repredict(const std::vector<double>& stamps) {
  if (predictions_.empty() || scene_ == nullptr) return false;
  for (Prediction& p : predictions_) {
    if (p.pose >= static_cast<int>(stamps.size())) continue;
    p.shape = scene_->ShapeAt(p.obstacle, stamps[p.pose]);
  }
  return true;
}

int TebProblem::OffsetOf(const double* block) const {
  if (block >= first_dt_ && block < first_dt_ + num_intervals_) {
    return 4 * static_cast<int>(block - first_dt_);
  }
  const int pose = static_cast<int>((block - first_pose_) / 3);
  return pose == 0 || pose == num_intervals_ ? -1 : 4 * pose - 3;
}

void CostDeleter::operator()(ceres::CostFunction* cost) const {
  if (in_place) {
    cost->~CostFunction();  // virtual: the cost function's own destructor
  } else {
    delete cost;
  }
}

void TebProblem::Add(const char* term, ceres::CostFunction* cost,
                     std::initializer_list<double*> blocks) {
  CostArena* arena = cost_arena();
  costs_.emplace_back(cost, CostDeleter{arena != nullptr && arena->Owns(cost)});
  terms_.push_back(term);
  BandResidualBlock b;
  b.cost = cost;
  b.window = arena != nullptr ? arena->TakeWindow(cost) : nullptr;
  // The term table's blocks (code, not input) stay within the bound the
  // split bookkeeping relies on.
  assert(cost->num_residuals() <= kMaxBlockResiduals);
  b.num_blocks = static_cast<int>(blocks.size());
  for (int k = 0; k < b.num_blocks; ++k) {
    b.values[k] = blocks.begin()[k];
    b.offset[k] = OffsetOf(b.values[k]);
    b.size[k] = cost->parameter_block_sizes()[k];
  }
  band_blocks_.push_back(b);
}

BandedLevenbergMarquardt TebProblem::MakeBandedSolver() const {
  const int unknowns = std::max(0, 4 * num_intervals_ - 3);
  std::vector<bool> is_dt(unknowns, false);
  for (int k = 0; k < num_intervals_; ++k) is_dt[4 * k] = true;
  return BandedLevenbergMarquardt(band_blocks_, unknowns, std::move(is_dt),
                                  dt_manifold_.get());
}

void TebProblem::ResetBandedSolver(BandedLevenbergMarquardt* solver) const {
  const int unknowns = std::max(0, 4 * num_intervals_ - 3);
  std::vector<bool> is_dt(unknowns, false);
  for (int k = 0; k < num_intervals_; ++k) is_dt[4 * k] = true;
  solver->Reset(band_blocks_, unknowns, is_dt, dt_manifold_.get());
}

TebProblem::TebProblem(Band* band, const Problem& p,
                       const std::vector<int>& via_attachment,
                       DtLowerBound dt_lower_bound,
                       const ObstacleTerms* obstacles, SplitState* split,
                       TebProblemBuffers* buffers)
    : split_(split),
      buffers_(buffers != nullptr && !buffers->in_use ? buffers : nullptr) {
  if (buffers_ != nullptr) {
    buffers_->in_use = true;
    costs_.swap(buffers_->costs);
    terms_.swap(buffers_->terms);
    heading_trig_.swap(buffers_->heading_trig);
    band_blocks_.swap(buffers_->band_blocks);
    costs_.clear();
    terms_.clear();
    heading_trig_.clear();
    band_blocks_.clear();
  }
  if (split_ != nullptr) split_->BeginProblem();
  const double dt_min = p.config.trajectory.dt_min;
  const int n = band->num_intervals();

  std::vector<Pose2>& poses = band->poses();
  std::vector<double>& dts = band->dts();
  static_assert(sizeof(Pose2) == 3 * sizeof(double),
                "poses must be contiguous triples");
  first_pose_ = poses[0].data();
  first_dt_ = dts.data();
  num_intervals_ = n;
  poses_ = &poses;
  dts_ = &dts;
  dt_min_ = dt_min;
  if (dt_lower_bound == DtLowerBound::kManifold) {
    dt_manifold_ = std::make_unique<DtLowerBoundManifold>(dt_min);
  }
  // Start strictly inside: the manifold needs dt > dt_min.
  for (int i = 0; i < n; ++i) {
    dts[i] = std::max(dts[i], dt_min * (1.0 + 1e-9) + 1e-12);
  }

  heading_trig_.assign(n + 1, HeadingTrig());
  // About six blocks per interval and two per associated obstacle (the
  // obstacle term and velocity_obstacle_ratio), two more with
  // segment_clearance (the segments on either side): reserved, not grown.
  size_t expected = 6 * static_cast<size_t>(n) + 8 + p.via_points.size();
  const size_t per_obstacle = p.config.obstacles.segment_clearance ? 4 : 2;
  if (obstacles != nullptr && obstacles->association != nullptr) {
    for (const std::vector<int>& a : *obstacles->association)
      expected += per_obstacle * a.size();
  }
  costs_.reserve(expected);
  terms_.reserve(expected);
  band_blocks_.reserve(expected);
  if (obstacles != nullptr) scene_ = obstacles->scene;
  TermBuilder terms(this, band, p, obstacles,
                    split_ != nullptr ? &split_->families() : nullptr,
                    &via_attachment);
  VisitTerms(terms);
}

TebProblem::~TebProblem() {
  if (buffers_ == nullptr) return;
  problem_.reset();  // before the cost functions it points to
  costs_.clear();
  buffers_->arena.Rewind();  // its cost functions are gone
  terms_.clear();
  heading_trig_.clear();
  band_blocks_.clear();
  buffers_->costs.swap(costs_);
  buffers_->terms.swap(terms_);
  buffers_->heading_trig.swap(heading_trig_);
  buffers_->band_blocks.swap(band_blocks_);
  buffers_->in_use = false;
}

ceres::Problem& TebProblem::problem() {
  if (problem_) return *problem_;
  ceres::Problem::Options po;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_ = std::make_unique<ceres::Problem>(po);
  const int n = num_intervals_;
  auto pose = [&](int i) { return (*poses_)[i].data(); };
  auto dt = [&](int i) { return &(*dts_)[i]; };
  // Parameter blocks first, so that bounds and manifolds can be set.
  for (int i = 0; i <= n; ++i) problem_->AddParameterBlock(pose(i), 3);
  for (int i = 0; i < n; ++i) {
    problem_->AddParameterBlock(dt(i), 1);
    if (dt_manifold_) {
      problem_->SetManifold(dt(i), dt_manifold_.get());
    } else {
      problem_->SetParameterLowerBound(dt(i), 0, dt_min_);
    }
  }
  problem_->SetParameterBlockConstant(pose(0));
  problem_->SetParameterBlockConstant(pose(n));
  std::vector<double*> blocks;
  for (const BandResidualBlock& b : band_blocks_) {
    blocks.assign(b.values.begin(), b.values.begin() + b.num_blocks);
    problem_->AddResidualBlock(const_cast<ceres::CostFunction*>(b.cost),
                               nullptr, blocks);
  }
  return *problem_;
}

std::map<std::string, double> TebProblem::BandCostPerTerm() {
  if (split_ == nullptr) return CostPerTerm();
  const bool active = split_->active;  // read by the blocks at evaluation
  split_->active = false;
  split_->no_margin = true;
  std::map<std::string, double> out = CostPerTerm();
  split_->active = active;
  split_->no_margin = false;
  return out;
}

std::map<std::string, double> TebProblem::CostPerTerm() {
  // As ceres::Problem::EvaluateResidualBlock (no loss function): a block
  // whose evaluation fails or is not finite is left out, the cost is 1/2 the
  // squared norm of its residuals, summed the way Ceres sums it (Eigen's
  // squaredNorm), so stats.cost is the same to the last bit.
  std::map<std::string, double> out;
  std::vector<double> r;
  for (size_t k = 0; k < band_blocks_.size(); ++k) {
    const BandResidualBlock& b = band_blocks_[k];
    const int m = b.cost->num_residuals();
    r.resize(m);
    if (!b.cost->Evaluate(b.values.data(), r.data(), nullptr)) continue;
    if (!std::all_of(r.begin(), r.end(),
                     [](double v) { return std::isfinite(v); }))
      continue;
    out[terms_[k]] +=
        0.5 * Eigen::Map<const Eigen::VectorXd>(r.data(), m).squaredNorm();
  }
  return out;
}

double TebProblem::TotalCost() {
  double cost = 0.0;
  problem().Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr,
                     nullptr);
  return cost;
}

}  // namespace tebvs
