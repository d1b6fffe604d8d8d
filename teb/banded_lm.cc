// The banded Levenberg-Marquardt iteration.
#include "teb/banded_lm.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iterator>
#include <utility>

#include "ceres/cost_function.h"
#include "costs/window_jacobian.h"
#include "teb/dt_manifold.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tebvs {

namespace {

// Right-looking: once column j of L is final, its outer product is taken off
// the trailing triangle. Every entry receives the same subtractions in the
// same order (column 0 first) as in the left-looking dot products (A(i,j) -
// sum_k L(i,k) L(j,k) in increasing k), so the factor is bit for bit the
// same, but the updates are independent instead of one chain of dependent
// subtractions per entry.
bool FactorBand(int n, int w, double* a, double* l, int from = 0) {
  const int w1 = w + 1;
  for (int j = from; j < n; ++j) {
    double* rj = a + static_cast<size_t>(j) * w1;
    const double s = rj[0];
    if (!(s > 0.0)) return false;
    const double d = std::sqrt(s);
    rj[0] = d;
    const int count = std::min(n - 1, j + w) - j;
    // l[w - u] = L(j + u, j): reversed, so that a row's update runs forward
    // through both arrays.
    for (int t = 1; t <= count; ++t) {
      double& lij = a[static_cast<size_t>(j + t) * w1 + t];
      lij = lij / d;
      l[w - t] = lij;
    }
    for (int t = 1; t <= count; ++t) {
      // Row i = j + t: ri[e] = A(i, i - e) for the columns j + 1 .. i, e = 0
      // .. t - 1, each less L(i, j) L(i - e, j) = li * lt[e].
      double* ri = a + static_cast<size_t>(j + t) * w1;
      const double li = l[w - t];
      const double* lt = l + (w - t);
      for (int e = 0; e < t; ++e) ri[e] -= li * lt[e];
    }
  }
  return true;
}

// Two doubles side by side (GCC / Clang vector extensions; SSE2 on x86-64):
// each lane is the IEEE operation a scalar loop does on it, so results are bit
// for bit those of the scalar code. (Four-wide vectors without AVX were split
// into slower code with spills.)
using V2 = double __attribute__((vector_size(16)));
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define TEBVS_WIDE_KERNELS 1
// Four doubles side by side, only inside functions compiled for AVX (the
// four-wide branch of AccumulateReversedBody).
using V4 = double __attribute__((vector_size(32)));
#endif

template <class V>
inline V Load(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V>
inline void Store(double* p, const V& v) {
  std::memcpy(p, &v, sizeof v);
}

// A block layout known at compile time: M residuals, parameter blocks of
// `size` unknowns starting at window column `rel`, no overlap.
struct Shape {
  int m, span, num_blocks;
  int rel[BandResidualBlock::kMaxBlocks];
  int size[BandResidualBlock::kMaxBlocks];
};
// An acceleration block (pose i, i + 1, i + 2, dt i, dt i + 1), a velocity
// block (pose i, i + 1, dt i), an obstacle block (pose i) and a kinematics or
// forward-drive block (pose i, i + 1: dt i is a gap) away from the held start
// and goal poses.
constexpr Shape kShapes[] = {
    {4, 11, 5, {0, 4, 8, 3, 7}, {3, 3, 3, 1, 1}},
    {4, 7, 3, {0, 4, 3, 0, 0}, {3, 3, 1, 0, 0}},
    {2, 3, 1, {0, 0, 0, 0, 0}, {3, 0, 0, 0, 0}},
    {1, 7, 2, {0, 4, 0, 0, 0}, {3, 3, 0, 0, 0}},
};

// Whether shape S leaves a column of its window unused (kinematics and
// forward drive: dt i lies between their poses).
constexpr bool ShapeHasGaps(const Shape& S) {
  bool used[16] = {};
  for (int k = 0; k < S.num_blocks; ++k) {
    for (int a = 0; a < S.size[k]; ++a) used[S.rel[k] + a] = true;
  }
  for (int c = 0; c < S.span; ++c) {
    if (!used[c]) return true;
  }
  return false;
}
constexpr bool kShapeGaps[] = {
    ShapeHasGaps(kShapes[0]), ShapeHasGaps(kShapes[1]),
    ShapeHasGaps(kShapes[2]), ShapeHasGaps(kShapes[3])};
static_assert(std::size(kShapeGaps) == std::size(kShapes));
static_assert(!kShapeGaps[0] && !kShapeGaps[1] && !kShapeGaps[2] &&
              kShapeGaps[3]);

// The shape of kShapes block `blk` has in its window [lo, lo + span), or
// -1. Every parameter block must be solved for and sit at the shape's
// column; the shapes' parameter blocks are disjoint, so a match never
// overlaps.
int MatchShape(const BandResidualBlock& blk, int lo, int span) {
  const int m = blk.cost->num_residuals();
  for (int sh = 0; sh < static_cast<int>(std::size(kShapes)); ++sh) {
    const Shape& S = kShapes[sh];
    bool match = S.m == m && S.span == span && S.num_blocks == blk.num_blocks;
    for (int k = 0; match && k < blk.num_blocks; ++k) {
      match = blk.offset[k] >= 0 && blk.offset[k] - lo == S.rel[k] &&
              blk.size[k] == S.size[k];
    }
    if (match) return sh;
  }
  return -1;
}

// Window column c of shape S: its parameter block (-1: a gap) and the
// column within it.
struct ShapeColumn {
  int block = -1, a = 0;
};
template <int S>
constexpr std::array<ShapeColumn, 16> ShapeColumns() {
  std::array<ShapeColumn, 16> out{};
  for (int k = 0; k < kShapes[S].num_blocks; ++k) {
    for (int a = 0; a < kShapes[S].size[k]; ++a) {
      out[kShapes[S].rel[k] + a].block = k;
      out[kShapes[S].rel[k] + a].a = a;
    }
  }
  return out;
}

// x[e] -= s * y[e] for e < N.
template <int N>
inline void SubScaled(double* x, double s, const double* y) {
  int e = 0;
  for (; e + 2 <= N; e += 2)
    Store(x + e, Load<V2>(x + e) - s * Load<V2>(y + e));
  if constexpr (N % 2 == 1) x[e] -= s * y[e];
}

// x[e] /= d for e < N.
template <int N>
inline void DivideAll(double* x, double d) {
  int e = 0;
  for (; e + 2 <= N; e += 2) Store(x + e, Load<V2>(x + e) / d);
  if constexpr (N % 2 == 1) x[e] /= d;
}

// Row j + T of the trailing triangle less L(j + T, j) times column j's
// entries (FactorBand's update of one row).
template <int W, int T>
inline void UpdateRow(double* rj, const double* l) {
  SubScaled<T>(rj + T * (W + 1), l[W - T], l + (W - T));
}
template <int W, int... T>
inline void UpdateRows(double* rj, const double* l,
                       std::integer_sequence<int, T...>) {
  (UpdateRow<W, T + 1>(rj, l), ...);
}

// FactorBand for a half-bandwidth W known at compile time, on the columns
// whose full W entries below the diagonal lie inside the matrix (the last W
// go through FactorBand): the same operations in the same order, the
// independent divisions and row updates side by side. The columns done are
// returned through `done`.
template <int W>
bool FactorBandFixed(int n, double* a, double* x, int* done) {
  constexpr int kW1 = W + 1;
  double l[W];
  int j = 0;
  for (; j + W < n; ++j) {
    double* rj = a + static_cast<size_t>(j) * kW1;
    const double s = rj[0];
    if (!(s > 0.0)) {
      *done = j;
      return false;
    }
    const double d = std::sqrt(s);
    rj[0] = d;
    // L(j + t, j) sits at rj[t * kW1 + t] = rj[t * (W + 2)]: gathered, divided
    // side by side, put back.
#pragma GCC unroll 16
    for (int t = 1; t <= W; ++t) l[W - t] = rj[t * (W + 2)];
    DivideAll<W>(l, d);
#pragma GCC unroll 16
    for (int t = 1; t <= W; ++t) rj[t * (W + 2)] = l[W - t];
    UpdateRows<W>(rj, l, std::make_integer_sequence<int, W>());
    // Column j of the forward substitution L y = b (SolveFactored's first
    // loop, the same operations), while the next column is factored.
    const double xj = x[j] / d;
    x[j] = xj;
#pragma GCC unroll 16
    for (int t = 1; t <= W; ++t) x[j + t] -= l[W - t] * xj;
  }
  *done = j;
  return true;
}

// L y = b by columns (each y_i taken off the next w entries as soon as it is
// final: the same subtractions in the same order as row by row), then L^T x =
// y by rows.
void SolveFactored(int n, int w, const double* a, double* x) {
  const int w1 = w + 1;
  for (int i = 0; i < n; ++i) {
    x[i] = x[i] / a[static_cast<size_t>(i) * w1];
    const double xi = x[i];
    const int count = std::min(n - 1, i + w) - i;
    for (int t = 1; t <= count; ++t)
      x[i + t] -= a[static_cast<size_t>(i + t) * w1 + t] * xi;
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = x[i];
    const int last = std::min(n - 1, i + w);
    for (int k = i + 1; k <= last; ++k)
      s -= a[static_cast<size_t>(k) * w1 + (k - i)] * x[k];
    x[i] = s / a[static_cast<size_t>(i) * w1];
  }
}

// SolveFactored for a half-bandwidth W known at compile time after
// FactorBandFixed, which did the forward substitution's first `full` = n - W
// columns: its last columns, then the back substitution with the rows with W
// entries beyond them unrolled; the same operations in the same order.
template <int W>
void SolveFactoredFixed(int n, const double* a, double* x) {
  constexpr int kW1 = W + 1;
  const int full = std::max(0, n - W);  // rows i with i + W <= n - 1
  int i = full;
  for (; i < n; ++i) {
    x[i] = x[i] / a[static_cast<size_t>(i) * kW1];
    const double xi = x[i];
    for (int t = 1; i + t < n; ++t)
      x[i + t] -= a[static_cast<size_t>(i + t) * kW1 + t] * xi;
  }
  for (i = n - 1; i >= full; --i) {
    double s = x[i];
    for (int k = i + 1; k < n; ++k)
      s -= a[static_cast<size_t>(k) * kW1 + (k - i)] * x[k];
    x[i] = s / a[static_cast<size_t>(i) * kW1];
  }
  for (; i >= 0; --i) {
    const double* col = a + static_cast<size_t>(i) * kW1;
    double s = x[i];
#pragma GCC unroll 16
    for (int t = 1; t <= W; ++t) s -= col[t * (W + 2)] * x[i + t];
    x[i] = s / col[0];
  }
}

}  // namespace

bool SolveBandedCholesky(int n, int w, double* band, double* b) {
  constexpr int kSmall = 64;
  double small[kSmall];
  std::vector<double> large;
  double* l = small;
  if (w > kSmall) {
    large.resize(w);
    l = large.data();
  }
  int from = 0;
  if (w == 10) {
    // The band's half-bandwidth (an acceleration block spans 11 unknowns).
    if (!FactorBandFixed<10>(n, band, b, &from)) return false;
  }
  if (!FactorBand(n, w, band, l, from)) return false;
  if (w == 10) {
    SolveFactoredFixed<10>(n, band, b);
  } else {
    SolveFactored(n, w, band, b);
  }
  return true;
}

bool SolveBandedCholesky(int n, int w, std::vector<double>* band,
                         std::vector<double>* b) {
  return SolveBandedCholesky(n, w, band->data(), b->data());
}

BandedLevenbergMarquardt::BandedLevenbergMarquardt(
    std::vector<BandResidualBlock> blocks, int num_unknowns,
    std::vector<bool> is_dt, const DtLowerBoundManifold* dt_manifold) {
  blocks_ = std::move(blocks);
  Setup(num_unknowns, is_dt, dt_manifold);
}

void BandedLevenbergMarquardt::Reset(
    const std::vector<BandResidualBlock>& blocks, int num_unknowns,
    const std::vector<bool>& is_dt, const DtLowerBoundManifold* dt_manifold) {
  blocks_.assign(blocks.begin(), blocks.end());
  Setup(num_unknowns, is_dt, dt_manifold);
}

// Everything but the blocks, as a new solver has it: each buffer assigned
// (or cleared) whole, so a reset solver keeps only its buffers' capacity.
void BandedLevenbergMarquardt::Setup(int num_unknowns,
                                     const std::vector<bool>& is_dt,
                                     const DtLowerBoundManifold* dt_manifold) {
  n_ = num_unknowns;
#ifdef TEBVS_WIDE_KERNELS
  wide_available_ = __builtin_cpu_supports("avx");
#endif
  wide_ = wide_available_;
  window_jacobians_ = true;
  is_dt_.assign(is_dt.begin(), is_dt.end());
  value_of_.assign(num_unknowns, nullptr);
  dt_manifold_ = dt_manifold;
  bandwidth_ = 0;
  max_residuals_ = 0;
  int max_jac = 0;
  int total_residuals = 0;
  for (const BandResidualBlock& b : blocks_) {
    // A block's window Jacobian is its own cost's (TebProblem::Add; checked
    // in debug builds only, without a cast per block in Release).
    assert(b.window == nullptr ||
           dynamic_cast<const WindowJacobianCost*>(b.cost) == b.window);
    total_residuals += b.cost->num_residuals();
    int lo = n_, hi = -1, cols = 0;
    for (int k = 0; k < b.num_blocks; ++k) {
      cols += b.size[k];
      if (b.offset[k] < 0) continue;
      for (int j = 0; j < b.size[k]; ++j)
        value_of_[b.offset[k] + j] = b.values[k] + j;
      lo = std::min(lo, b.offset[k]);
      hi = std::max(hi, b.offset[k] + b.size[k] - 1);
    }
    if (hi >= lo) bandwidth_ = std::max(bandwidth_, hi - lo);
    max_residuals_ = std::max(max_residuals_, b.cost->num_residuals());
    max_jac = std::max(max_jac, b.cost->num_residuals() * cols);
  }
  unread_.assign(n_, 0.0);
  for (int i = 0; i < n_; ++i) {
    if (value_of_[i] == nullptr) value_of_[i] = &unread_[i];
  }
  h_.assign(static_cast<size_t>(n_) * (bandwidth_ + 1), 0.0);
  g_.assign(n_, 0.0);
  residuals_.assign(max_residuals_, 0.0);
  at_x_.assign(total_residuals, 0.0);
  at_new_.assign(total_residuals, 0.0);
  at_x_valid_ = false;
  kept_ = false;
  kept_cost_ = 0.0;
  jacobian_storage_.assign(max_jac, 0.0);
  MakeWindows();
  state_.radius = 0.0;
  state_.nu = 2.0;
  state_.cost = 0.0;
  state_.need_linearize = false;
  state_.trials = 0;
  for (std::vector<double>* v :
       {&state_.x, &state_.x_new, &state_.step, &state_.band, &state_.rhs}) {
    v->clear();
    v->reserve(h_.size());
  }
}

void BandedLevenbergMarquardt::MakeWindows() {
  windows_.assign(blocks_.size(), Window());
  std::vector<int> seen;
  int max_span = 0;
  // The windows first: their total span sizes window_used_ once.
  size_t total = 0;
  for (size_t b = 0; b < blocks_.size(); ++b) {
    const BandResidualBlock& blk = blocks_[b];
    Window& w = windows_[b];
    int lo = n_, hi = -1;
    for (int k = 0; k < blk.num_blocks; ++k) {
      if (blk.offset[k] < 0) continue;
      lo = std::min(lo, blk.offset[k]);
      hi = std::max(hi, blk.offset[k] + blk.size[k] - 1);
    }
    w.lo = hi >= lo ? lo : 0;
    w.span = hi >= lo ? hi - lo + 1 : 0;
    w.used = static_cast<int>(total);
    total += w.span;
    max_span = std::max(max_span, w.span);
  }
  window_used_.assign(total, 0);
  seen.resize(max_span);
  for (size_t b = 0; b < blocks_.size(); ++b) {
    const BandResidualBlock& blk = blocks_[b];
    Window& w = windows_[b];
    // The band's layouts first: a block of one of kShapes has disjoint
    // parameter blocks (no overlap), and its gaps are the shape's, so the
    // general pass below would find the same flags.
    const int shape = MatchShape(blk, w.lo, w.span);
    if (shape >= 0) {
      const Shape& S = kShapes[shape];
      for (int k = 0; k < S.num_blocks; ++k) {
        for (int a = 0; a < S.size[k]; ++a)
          window_used_[w.used + S.rel[k] + a] = 1;
      }
      w.gaps = kShapeGaps[shape];
      w.shape = shape;
      continue;
    }
    std::fill(seen.begin(), seen.begin() + w.span, 0);
    for (int k = 0; k < blk.num_blocks; ++k) {
      if (blk.offset[k] < 0) continue;
      for (int a = 0; a < blk.size[k]; ++a) {
        const int c = blk.offset[k] - w.lo + a;
        w.overlap = w.overlap || seen[c]++ > 0;
        window_used_[w.used + c] = 1;
      }
    }
    for (int c = 0; c < w.span; ++c) w.gaps = w.gaps || !seen[c];
  }
  window_stride_ = max_span;
  window_jac_.assign(static_cast<size_t>(max_span) * max_residuals_, 0.0);
}

void BandedLevenbergMarquardt::Gather(std::vector<double>* x) const {
  x->resize(n_);
  for (int i = 0; i < n_; ++i) (*x)[i] = *value_of_[i];
}

void BandedLevenbergMarquardt::Scatter(const std::vector<double>& x) {
  for (int i = 0; i < n_; ++i) *value_of_[i] = x[i];
}

bool BandedLevenbergMarquardt::EvaluateCost(double* cost) {
  double c = 0.0;
  double* r = at_new_.data();  // block after block
  for (const BandResidualBlock& b : blocks_) {
    if (!b.cost->Evaluate(b.values.data(), r, nullptr)) return false;
    const int m = b.cost->num_residuals();
    for (int i = 0; i < m; ++i) c += r[i] * r[i];
    r += m;
  }
  *cost = 0.5 * c;
  return std::isfinite(*cost);
}

double BandedLevenbergMarquardt::Cost() {
  double c = 0.0;
  return EvaluateCost(&c) ? c : std::numeric_limits<double>::infinity();
}

namespace {

// J^T J (lower band, row lo + c holding columns lo + c - d at h[d]) and J^T r
// of one block whose Jacobian is given by window column (jt[c * M + i] =
// dr_i / dx_{lo + c}). Every entry is the same sum in the same order as the
// block-by-block loops of AccumulateGeneral (row's J times column's J, i
// increasing), so the band is bit for bit the same.
template <int M, bool kGaps>
void AccumulateWindow(const double* jt, const double* r, const char* used,
                      int span, int lo, int w1, double* h, double* g) {
  for (int c = 0; c < span; ++c) {
    if (kGaps && !used[c]) continue;
    const double* jc = jt + c * M;
    double gr = 0.0;
    for (int i = 0; i < M; ++i) gr += jc[i] * r[i];
    g[lo + c] += gr;
    double* row = h + static_cast<size_t>(lo + c) * w1 + c;  // row[-e]
    for (int e = 0; e <= c; ++e) {
      if (kGaps && !used[e]) continue;
      const double* je = jt + e * M;
      double s = 0.0;
      for (int i = 0; i < M; ++i) s += jc[i] * je[i];
      row[-e] += s;
    }
  }
}

// AccumulateWindow without gaps, on the Jacobian by reversed window column
// (rv[i * stride + span - 1 - c] = dr_i / dx_{lo + c}): row lo + c of the band
// holds columns lo + c - k at h[.. + k] for k = c .. 0, so the entries of a
// row and the Jacobian columns they pair with both run forward in memory and
// two of a row's sums are formed side by side. Each sum starts at 0 and adds
// the products in increasing i, as AccumulateWindow's do: bit for bit the
// same band.
// kSpan > 0: span is kSpan (the loops unrolled for the common blocks).
// kWide: four entries of a row at a time, then two, then one (AVX); each
// entry the same sum in the same order as two at a time, so the band is bit
// for bit the same either way (no FMA: AVX alone has none, and every target
// is built with -ffp-contract=off for a user's -march=native).
template <int M, int kSpan, bool kWide>
__attribute__((always_inline)) inline void AccumulateReversedBody(
    const double* rv, int stride, const double* r, int span_arg, int lo, int w1,
    double* h, double* g) {
  const int span = kSpan > 0 ? kSpan : span_arg;
#pragma GCC unroll 12
  for (int c = 0; c < span; ++c) {
    const int cr = span - 1 - c;  // column c in the reversed layout
    double jc[M];
    for (int i = 0; i < M; ++i) jc[i] = rv[i * stride + cr];
    double gr = 0.0;
    for (int i = 0; i < M; ++i) gr += jc[i] * r[i];
    g[lo + c] += gr;
    // row[k], k = 0 .. c, is column lo + c - k: reversed index cr + k.
    double* row = h + static_cast<size_t>(lo + c) * w1;
    int k = 0;
#ifdef TEBVS_WIDE_KERNELS
    if constexpr (kWide) {
      for (; k + 4 <= c + 1; k += 4) {
        V4 sum = {0.0, 0.0, 0.0, 0.0};
        for (int i = 0; i < M; ++i) {
          V4 x;
          std::memcpy(&x, rv + i * stride + cr + k, sizeof x);
          sum += jc[i] * x;
        }
        V4 y;
        std::memcpy(&y, row + k, sizeof y);
        y += sum;
        std::memcpy(row + k, &y, sizeof y);
      }
    }
#endif
    for (; k + 2 <= c + 1; k += 2) {
      V2 sum = {0.0, 0.0};
      for (int i = 0; i < M; ++i)
        sum += jc[i] * Load<V2>(rv + i * stride + cr + k);
      Store(row + k, Load<V2>(row + k) + sum);
    }
    if (k <= c) {
      double sum = 0.0;
      for (int i = 0; i < M; ++i) sum += jc[i] * rv[i * stride + cr + k];
      row[k] += sum;
    }
  }
}

template <int M, int kSpan = 0>
void AccumulateReversed(const double* rv, int stride, const double* r,
                        int span_arg, int lo, int w1, double* h, double* g) {
  AccumulateReversedBody<M, kSpan, false>(rv, stride, r, span_arg, lo, w1, h,
                                          g);
}

#ifdef TEBVS_WIDE_KERNELS
template <int M, int kSpan = 0>
__attribute__((target("avx"))) void AccumulateReversedWide(
    const double* rv, int stride, const double* r, int span_arg, int lo, int w1,
    double* h, double* g) {
  AccumulateReversedBody<M, kSpan, true>(rv, stride, r, span_arg, lo, w1, h, g);
}
#endif

// AccumulateReversed or, with `wide` (the CPU has AVX), its four-wide twin.
template <int M, int kSpan = 0>
void AccumulateReversedOn(bool wide, const double* rv, int stride,
                          const double* r, int span_arg, int lo, int w1,
                          double* h, double* g) {
#ifdef TEBVS_WIDE_KERNELS
  if (wide) {
    return AccumulateReversedWide<M, kSpan>(rv, stride, r, span_arg, lo, w1, h,
                                            g);
  }
#else
  (void)wide;
#endif
  AccumulateReversed<M, kSpan>(rv, stride, r, span_arg, lo, w1, h, g);
}

// AccumulateWindow for shape kShapes[S] (with gaps), reading the block's
// Jacobian in place: the same sums in the same order.
template <int S>
void AccumulateShape(double* const* jac, const double* r, int lo, int w1,
                     double* h, double* g) {
  constexpr Shape kS = kShapes[S];
  constexpr int M = kS.m;
  constexpr std::array<ShapeColumn, 16> kCols = ShapeColumns<S>();
#pragma GCC unroll 16
  for (int c = 0; c < kS.span; ++c) {
    if (kCols[c].block < 0) continue;
    const double* jc = jac[kCols[c].block] + kCols[c].a;
    const int sc = kS.size[kCols[c].block];
    double gr = 0.0;
    for (int i = 0; i < M; ++i) gr += jc[i * sc] * r[i];
    g[lo + c] += gr;
    double* row = h + static_cast<size_t>(lo + c) * w1 + c;  // row[-e]
#pragma GCC unroll 16
    for (int e = 0; e <= c; ++e) {
      if (kCols[e].block < 0) continue;
      const double* je = jac[kCols[e].block] + kCols[e].a;
      const int se = kS.size[kCols[e].block];
      double sum = 0.0;
      for (int i = 0; i < M; ++i) sum += jc[i * sc] * je[i * se];
      row[-e] += sum;
    }
  }
}

// Whether residual i of a shape-S block has a zero Jacobian row.
template <int S>
bool ZeroRow(double* const* jac, int i) {
  constexpr Shape kS = kShapes[S];
  bool zero = true;
#pragma GCC unroll 8
  for (int k = 0; k < kS.num_blocks; ++k)
#pragma GCC unroll 4
    for (int a = 0; a < kS.size[k]; ++a)
      zero = zero && jac[k][i * kS.size[k] + a] == 0.0;
  return zero;
}

// A shape-S block (no gaps) through AccumulateReversed on its active
// residuals only: a residual that is 0 with a zero Jacobian row (a penalty
// whose constraint holds) adds a product of zeros, +-0, to every sum of the
// block, and a sum starts at +0, so it is +0 with or without them; the band
// and gradient entries it is added to are never -0 (they start at +0 and
// gain such sums), so adding +0 leaves them as they are. Leaving those
// residuals out (and the block, when none is left) is exact.
template <int S>
void AccumulateActive(bool wide, double* const* jac, double* rv, int stride,
                      const double* r, int lo, int w1, double* h, double* g) {
  constexpr Shape kS = kShapes[S];
  int active[kS.m];
  double ra[kS.m];
  int na = 0;
  for (int i = 0; i < kS.m; ++i) {
    if (r[i] == 0.0 && ZeroRow<S>(jac, i)) continue;
    active[na] = i;
    ra[na++] = r[i];
  }
  if (na == 0) return;
#pragma GCC unroll 8
  for (int k = 0; k < kS.num_blocks; ++k) {
    // The active rows' Jacobian by reversed window column (as
    // AccumulateReversed reads it), rows 0 .. na - 1.
    const int size = kS.size[k];
    const int first = kS.span - 1 - kS.rel[k];
    for (int q = 0; q < na; ++q) {
      const double* src = jac[k] + active[q] * size;
#pragma GCC unroll 4
      for (int a = 0; a < size; ++a) rv[q * stride + first - a] = src[a];
    }
  }
  switch (na) {
    case 1:
      return AccumulateReversedOn<1, kS.span>(wide, rv, stride, ra, kS.span, lo,
                                              w1, h, g);
    case 2:
      return AccumulateReversedOn<2, kS.span>(wide, rv, stride, ra, kS.span, lo,
                                              w1, h, g);
    case 3:
      return AccumulateReversedOn<3, kS.span>(wide, rv, stride, ra, kS.span, lo,
                                              w1, h, g);
    default:
      return AccumulateReversedOn<4, kS.span>(wide, rv, stride, ra, kS.span, lo,
                                              w1, h, g);
  }
}

// AccumulateActive on a Jacobian already by reversed window column, rows 0 ..
// m - 1 of rv (WindowJacobianCost::EvaluateWindow): the active rows moved up
// to rows 0 .. na - 1, so the kernel reads what AccumulateActive's copy
// gives it (a row's entries are the values ZeroRow tests there).
template <int S>
void AccumulateActiveRows(bool wide, double* rv, int stride, const double* r,
                          int lo, int w1, double* h, double* g) {
  constexpr Shape kS = kShapes[S];
  static_assert(!kShapeGaps[S]);
  double ra[kS.m];
  int na = 0;
  for (int i = 0; i < kS.m; ++i) {
    double* row = rv + i * stride;
    if (r[i] == 0.0) {
      bool zero = true;
#pragma GCC unroll 12
      for (int c = 0; c < kS.span; ++c) zero = zero && row[c] == 0.0;
      if (zero) continue;
    }
    if (na != i) std::copy(row, row + kS.span, rv + na * stride);
    ra[na++] = r[i];
  }
  switch (na) {
    case 0:
      return;
    case 1:
      return AccumulateReversedOn<1, kS.span>(wide, rv, stride, ra, kS.span, lo,
                                              w1, h, g);
    case 2:
      return AccumulateReversedOn<2, kS.span>(wide, rv, stride, ra, kS.span, lo,
                                              w1, h, g);
    case 3:
      return AccumulateReversedOn<3, kS.span>(wide, rv, stride, ra, kS.span, lo,
                                              w1, h, g);
    default:
      return AccumulateReversedOn<4, kS.span>(wide, rv, stride, ra, kS.span, lo,
                                              w1, h, g);
  }
}

// Evaluates block `blk` of shape S into rv by reversed window column and
// accumulates it (AccumulateActiveRows).
template <int S>
bool LinearizeWindow(const BandResidualBlock& blk, bool wide, double* r,
                     double* rv, int stride, int lo, int w1, double* h,
                     double* g) {
  constexpr Shape kS = kShapes[S];
  int first[BandResidualBlock::kMaxBlocks];
  for (int k = 0; k < kS.num_blocks; ++k) first[k] = kS.span - 1 - kS.rel[k];
  if (!blk.window->EvaluateWindow(blk.values.data(), r, rv, stride, first))
    return false;
  AccumulateActiveRows<S>(wide, rv, stride, r, lo, w1, h, g);
  return true;
}

template <int M>
void AccumulateWindow(bool gaps, const double* jt, const double* r,
                      const char* used, int span, int lo, int w1, double* h,
                      double* g) {
  if (gaps) {
    AccumulateWindow<M, true>(jt, r, used, span, lo, w1, h, g);
  } else {
    AccumulateWindow<M, false>(jt, r, used, span, lo, w1, h, g);
  }
}

}  // namespace

void BandedLevenbergMarquardt::AccumulateGeneral(const BandResidualBlock& b,
                                                 double* const* jac) {
  const int w1 = bandwidth_ + 1;
  const int m = b.cost->num_residuals();
  for (int p = 0; p < b.num_blocks; ++p) {
    if (b.offset[p] < 0) continue;
    const double* jp = jac[p];
    for (int a = 0; a < b.size[p]; ++a) {
      const int row = b.offset[p] + a;
      double gr = 0.0;
      for (int i = 0; i < m; ++i) gr += jp[i * b.size[p] + a] * residuals_[i];
      g_[row] += gr;
      for (int q = 0; q < b.num_blocks; ++q) {
        if (b.offset[q] < 0) continue;
        const double* jq = jac[q];
        for (int e = 0; e < b.size[q]; ++e) {
          const int col = b.offset[q] + e;
          if (col > row) continue;
          double s = 0.0;
          for (int i = 0; i < m; ++i)
            s += jp[i * b.size[p] + a] * jq[i * b.size[q] + e];
          h_[row * w1 + (row - col)] += s;
        }
      }
    }
  }
}

void BandedLevenbergMarquardt::Accumulate(size_t b, double* const* jac) {
  const BandResidualBlock& blk = blocks_[b];
  const Window& w = windows_[b];
  const int m = blk.cost->num_residuals();
  if (w.overlap || m > 4) {
    AccumulateGeneral(blk, jac);
    return;
  }
  const int w1 = bandwidth_ + 1;
  const double* r = residuals_.data();
  if (w.shape >= 0) {
    double* rv = window_jac_.data();
    const int stride = window_stride_;
    double* h = h_.data();
    double* g = g_.data();
    switch (w.shape) {
      case 0:
        return AccumulateActive<0>(wide_, jac, rv, stride, r, w.lo, w1, h, g);
      case 1:
        return AccumulateActive<1>(wide_, jac, rv, stride, r, w.lo, w1, h, g);
      case 2:
        return AccumulateActive<2>(wide_, jac, rv, stride, r, w.lo, w1, h, g);
      default:
        if (r[0] == 0.0 && ZeroRow<3>(jac, 0)) return;  // see AccumulateActive
        return AccumulateShape<3>(jac, r, w.lo, w1, h, g);
    }
  }
  if (!w.gaps) {
    // By reversed window column, rows of window_stride_.
    double* rv = window_jac_.data();
    const int stride = window_stride_;
    for (int k = 0; k < blk.num_blocks; ++k) {
      if (blk.offset[k] < 0) continue;
      const int size = blk.size[k];
      const int first = w.span - 1 - (blk.offset[k] - w.lo);  // its column 0
      for (int i = 0; i < m; ++i)
        for (int a = 0; a < size; ++a)
          rv[i * stride + first - a] = jac[k][i * size + a];
    }
    switch (m) {
      case 1:
        return AccumulateReversedOn<1>(wide_, rv, stride, r, w.span, w.lo, w1,
                                       h_.data(), g_.data());
      case 2:
        return AccumulateReversedOn<2>(wide_, rv, stride, r, w.span, w.lo, w1,
                                       h_.data(), g_.data());
      case 3:
        return AccumulateReversedOn<3>(wide_, rv, stride, r, w.span, w.lo, w1,
                                       h_.data(), g_.data());
      default:
        return AccumulateReversedOn<4>(wide_, rv, stride, r, w.span, w.lo, w1,
                                       h_.data(), g_.data());
    }
  }
  // The Jacobian by window column: jt[c * m + i].
  double* jt = window_jac_.data();
  if (w.gaps) std::fill(jt, jt + static_cast<size_t>(w.span) * m, 0.0);
  for (int k = 0; k < blk.num_blocks; ++k) {
    if (blk.offset[k] < 0) continue;
    const int size = blk.size[k];
    double* dst = jt + static_cast<size_t>(blk.offset[k] - w.lo) * m;
    for (int i = 0; i < m; ++i)
      for (int a = 0; a < size; ++a) dst[a * m + i] = jac[k][i * size + a];
  }
  const char* used = window_used_.data() + w.used;
  switch (m) {
    case 1:
      return AccumulateWindow<1>(w.gaps, jt, r, used, w.span, w.lo, w1,
                                 h_.data(), g_.data());
    case 2:
      return AccumulateWindow<2>(w.gaps, jt, r, used, w.span, w.lo, w1,
                                 h_.data(), g_.data());
    case 3:
      return AccumulateWindow<3>(w.gaps, jt, r, used, w.span, w.lo, w1,
                                 h_.data(), g_.data());
    default:
      return AccumulateWindow<4>(w.gaps, jt, r, used, w.span, w.lo, w1,
                                 h_.data(), g_.data());
  }
}

// The blocks Linearize evaluates through LinearizeWindow.
bool BandedLevenbergMarquardt::WindowPath(size_t b) const {
  const Window& w = windows_[b];
  return blocks_[b].window != nullptr && window_jacobians_ && w.shape >= 0 &&
         w.shape <= 2 && !w.overlap;
}

int BandedLevenbergMarquardt::window_blocks() const {
  int n = 0;
  for (size_t b = 0; b < blocks_.size(); ++b) n += WindowPath(b) ? 1 : 0;
  return n;
}

bool BandedLevenbergMarquardt::Linearize(double* cost, BlockSink* sink) {
  std::fill(h_.begin(), h_.end(), 0.0);
  std::fill(g_.begin(), g_.end(), 0.0);
  double c = 0.0;
  std::array<double*, BandResidualBlock::kMaxBlocks> jac{};
  for (size_t b = 0; b < blocks_.size(); ++b) {
    const BandResidualBlock& blk = blocks_[b];
    const int m = blk.cost->num_residuals();
    if (sink == nullptr && WindowPath(b)) {
      const Window& w = windows_[b];
      // The common layouts without the copy from Ceres's layout: the
      // residuals and Jacobian Evaluate gives, the same sums (Accumulate).
      double* r = residuals_.data();
      double* rv = window_jac_.data();
      const int w1 = bandwidth_ + 1;
      bool ok = false;
      switch (w.shape) {
        case 0:
          ok = LinearizeWindow<0>(blk, wide_, r, rv, window_stride_, w.lo, w1,
                                  h_.data(), g_.data());
          break;
        case 1:
          ok = LinearizeWindow<1>(blk, wide_, r, rv, window_stride_, w.lo, w1,
                                  h_.data(), g_.data());
          break;
        default:
          ok = LinearizeWindow<2>(blk, wide_, r, rv, window_stride_, w.lo, w1,
                                  h_.data(), g_.data());
          break;
      }
      if (!ok) return false;
      for (int i = 0; i < m; ++i) c += r[i] * r[i];
      continue;
    }
    double* next = jacobian_storage_.data();
    for (int k = 0; k < blk.num_blocks; ++k) {
      jac[k] = blk.offset[k] < 0 ? nullptr : next;
      next += m * blk.size[k];
    }
    if (!blk.cost->Evaluate(blk.values.data(), residuals_.data(), jac.data()))
      return false;
    for (int i = 0; i < m; ++i) c += residuals_[i] * residuals_[i];
    if (sink != nullptr)
      sink->Block(b, residuals_.data(), jacobian_storage_.data());
    Accumulate(b, jac.data());
  }
  *cost = 0.5 * c;
  return std::isfinite(*cost);
}

bool BandedLevenbergMarquardt::LinearizeAndKeep(BlockSink* sink) {
  kept_ = Linearize(&kept_cost_, sink);
  return kept_;
}

bool BandedLevenbergMarquardt::LinearizeAt(std::vector<double>* band,
                                           std::vector<double>* gradient) {
  double cost = 0.0;
  kept_ = false;
  const bool ok = Linearize(&cost);
  *band = h_;
  *gradient = g_;
  return ok;
}

// The Gauss-Newton model along a step: g^T d, d^T H d, |d|^2 and |x|^2.
struct BandedLevenbergMarquardt::StepModel {
  double gd = 0.0, dhd = 0.0, step_norm = 0.0, x_norm = 0.0;
};

BandedLmSummary BandedLevenbergMarquardt::Solve(const BandedLmOptions& o) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  BandedLmSummary sum;
  sum.history.reserve(static_cast<size_t>(std::max(0, o.max_iterations)) *
                      (std::max(0, o.max_trials_per_iteration) + 1));
  LmState& s = state_;
  s.radius = o.initial_trust_region_radius;
  s.nu = 2.0;
  s.cost = 0.0;
  s.need_linearize = false;
  s.trials = 0;
  // Residuals at x only from an accepted step's cost evaluation: the plain
  // evaluation of the blocks, as TebProblem::EvaluateSplit does it (the
  // linearization's autodiff values may differ in the last bits).
  at_x_valid_ = false;
  // A kept linearization (LinearizeAndKeep) is the one this would compute:
  // the same blocks evaluated at the same values and state.
  if (kept_) {
    kept_ = false;
    s.cost = kept_cost_;
  } else if (!Linearize(&s.cost)) {
    sum.termination = BandedLmSummary::Termination::kFailure;
    return sum;
  }
  sum.initial_cost = sum.final_cost = s.cost;
  Gather(&s.x);
  while (sum.successful_steps < o.max_iterations) {
    if (s.trials >= o.max_trials_per_iteration)
      break;  // no acceptable step: as g2o, give up
    // The first iteration always runs: a plan under any budget makes progress.
    if (o.max_time_seconds > 0 && sum.iterations > 0 &&
        std::chrono::duration<double>(Clock::now() - start).count() >=
            o.max_time_seconds) {
      sum.time_limit = true;
      break;
    }
    if (!Trial(o, &s, &sum)) break;
  }
  Scatter(s.x);
  sum.final_trust_region_radius = s.radius;
  return sum;
}

bool BandedLevenbergMarquardt::Trial(const BandedLmOptions& o, LmState* s,
                                     BandedLmSummary* sum) {
  if (s->need_linearize && !Linearize(&s->cost)) {
    sum->termination = BandedLmSummary::Termination::kFailure;
    return false;
  }
  s->need_linearize = false;
  if (MaxGradient() <= o.gradient_tolerance) {
    sum->termination = BandedLmSummary::Termination::kConvergence;
    return false;
  }
  BuildDampedSystem(o.min_lm_diagonal, s);
  ++sum->iterations;
  SolverIteration record;
  record.iteration = sum->iterations;
  record.cost = s->cost;
  record.trust_region_radius = s->radius;
  s->step = s->rhs;
  if (!SolveBandedCholesky(n_, bandwidth_, &s->band, &s->step)) {
    sum->history.push_back(record);
    s->radius /= s->nu;
    s->nu *= 2.0;
    ++s->trials;
    return true;
  }
  const StepModel m = ModelStep(*s);
  record.step_norm = std::sqrt(m.step_norm);
  if (std::sqrt(m.step_norm) <=
      o.parameter_tolerance * (std::sqrt(m.x_norm) + o.parameter_tolerance)) {
    sum->history.push_back(record);
    sum->termination = BandedLmSummary::Termination::kConvergence;
    return false;
  }
  // Predicted decrease of the Gauss-Newton model: -(g^T d + 1/2 d^T H d).
  const double predicted = -(m.gd + 0.5 * m.dhd);
  ApplyStep(s);
  return AcceptOrReject(o, predicted, &record, s, sum);
}

double BandedLevenbergMarquardt::MaxGradient() const {
  double gmax = 0.0;
  for (int i = 0; i < n_; ++i) gmax = std::max(gmax, std::abs(g_[i]));
  return gmax;
}

void BandedLevenbergMarquardt::BuildDampedSystem(double min_lm_diagonal,
                                                 LmState* s) const {
  // Damped system in unscaled unknowns: (H + diag(damp)) step = -g.
  const int w1 = bandwidth_ + 1;
  s->band = h_;
  s->rhs.resize(n_);
  int j = 0;
#if defined(__SSE2__)
  // Two unknowns at a time: sqrt, max, min and the divisions are each lane's
  // IEEE operation, and max / min pick as std::max / std::clamp do (MAXPD
  // returns its second operand unless the first is greater, NaN included), so
  // every entry is bit for bit the scalar loop's.
  const __m128d one = _mm_set1_pd(1.0), zero = _mm_setzero_pd();
  const __m128d lo = _mm_set1_pd(min_lm_diagonal), hi = _mm_set1_pd(1e32);
  const __m128d radius = _mm_set1_pd(s->radius);
  for (; j + 2 <= n_; j += 2) {
    const __m128d hjj = _mm_set_pd(h_[(j + 1) * w1], h_[j * w1]);
    const __m128d sj =
        _mm_div_pd(one, _mm_add_pd(one, _mm_sqrt_pd(_mm_max_pd(zero, hjj))));
    // std::clamp(v, lo, hi): v < lo ? lo : (hi < v ? hi : v).
    const __m128d scaled =
        _mm_min_pd(hi, _mm_max_pd(lo, _mm_mul_pd(_mm_mul_pd(hjj, sj), sj)));
    const __m128d add =
        _mm_div_pd(_mm_div_pd(scaled, _mm_mul_pd(sj, sj)), radius);
    double lanes[2];
    _mm_storeu_pd(lanes, add);
    s->band[j * w1] += lanes[0];
    s->band[(j + 1) * w1] += lanes[1];
    s->rhs[j] = -g_[j];
    s->rhs[j + 1] = -g_[j + 1];
  }
#endif
  for (; j < n_; ++j) {
    const double hjj = h_[j * w1];
    const double sj = 1.0 / (1.0 + std::sqrt(std::max(hjj, 0.0)));
    const double scaled = std::clamp(hjj * sj * sj, min_lm_diagonal, 1e32);
    s->band[j * w1] += scaled / (sj * sj) / s->radius;
    s->rhs[j] = -g_[j];
  }
}

BandedLevenbergMarquardt::StepModel BandedLevenbergMarquardt::ModelStep(
    const LmState& s) const {
  const int w1 = bandwidth_ + 1;
  const std::vector<double>& step = s.step;
  StepModel m;
  // The band's w = 10: rows with 10 entries on both sides unrolled.
  constexpr int kW = 10;
  const bool fixed = bandwidth_ == kW;
  for (int i = 0; i < n_; ++i) {
    m.gd += g_[i] * step[i];
    m.step_norm += step[i] * step[i];
    m.x_norm += s.x[i] * s.x[i];
    if (fixed && i >= kW && i + kW < n_) {
      const double* hi = h_.data() + static_cast<size_t>(i) * (kW + 1);
      double hd = hi[0] * step[i];
#pragma GCC unroll 16
      for (int j = i - kW; j < i; ++j) hd += hi[i - j] * step[j];
#pragma GCC unroll 16
      for (int t = 1; t <= kW; ++t) hd += hi[t * (kW + 2)] * step[i + t];
      m.dhd += step[i] * hd;
      continue;
    }
    double hd = h_[i * w1] * step[i];
    for (int j = std::max(0, i - bandwidth_); j < i; ++j)
      hd += h_[i * w1 + (i - j)] * step[j];
    for (int j = i + 1; j <= std::min(n_ - 1, i + bandwidth_); ++j) {
      hd += h_[j * w1 + (j - i)] * step[j];
    }
    m.dhd += step[i] * hd;
  }
  return m;
}

void BandedLevenbergMarquardt::ApplyStep(LmState* s) {
  s->x_new = s->x;
  for (int i = 0; i < n_; ++i) {
    if (is_dt_[i] && dt_manifold_ != nullptr) {
      dt_manifold_->Plus(&s->x[i], &s->step[i], &s->x_new[i]);
    } else {
      s->x_new[i] = s->x[i] + s->step[i];
    }
  }
  Scatter(s->x_new);
}

bool BandedLevenbergMarquardt::AcceptOrReject(const BandedLmOptions& o,
                                              double predicted,
                                              SolverIteration* record,
                                              LmState* s,
                                              BandedLmSummary* sum) {
  double new_cost = 0.0;
  const bool ok = EvaluateCost(&new_cost);
  const double rho =
      ok && predicted > 0 ? (s->cost - new_cost) / predicted : -1.0;
  if (ok && rho > o.min_relative_decrease) {
    ++sum->successful_steps;
    s->trials = 0;
    const double change = s->cost - new_cost;
    s->x.swap(s->x_new);
    at_x_.swap(at_new_);  // the residuals at the new x
    at_x_valid_ = true;
    s->cost = new_cost;
    sum->final_cost = s->cost;
    record->cost = s->cost;
    record->cost_change = change;
    record->step_is_successful = true;
    sum->history.push_back(*record);
    s->radius = std::min(
        1e16,
        s->radius / std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3)));
    s->nu = 2.0;
    s->need_linearize = true;
    if (change <= o.function_tolerance * (s->cost + change)) {
      sum->termination = BandedLmSummary::Termination::kConvergence;
      return false;
    }
    return true;
  }
  sum->history.push_back(*record);
  Scatter(s->x);
  ++s->trials;
  s->radius /= s->nu;
  s->nu *= 2.0;
  if (s->radius < 1e-32) {
    sum->termination = BandedLmSummary::Termination::kConvergence;
    return false;
  }
  return true;
}

}  // namespace tebvs
