// The banded Cholesky of one Levenberg-Marquardt step (docs/design.md,
// "Speed"): the hand-written right-looking factor SolveBandedCholesky, the
// left-looking one it replaced, and, when CMake found LAPACK, LAPACK's
// dpbtrf + dpbtrs (upper band, the layout copied in as part of the cost). n =
// 241 unknowns is a 61-pose band (reference_A); w = 10 the band's
// half-bandwidth.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "teb/banded_lm.h"

#ifdef TEBVS_BENCH_LAPACK
extern "C" {
void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab,
             const int* ldab, int* info);
void dpbtrs_(const char* uplo, const int* n, const int* kd, const int* nrhs,
             const double* ab, const int* ldab, double* b, const int* ldb,
             int* info);
}
#endif

namespace tebvs {
namespace {

constexpr int kW = 10;

// A diagonally dominant band matrix (rows: a_ii, a_i,i-1, ...) and a
// right-hand side.
struct BandSystem {
  explicit BandSystem(int n) : band(static_cast<size_t>(n) * (kW + 1)), b(n) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < n; ++i) {
      b[i] = u(rng);
      band[i * (kW + 1)] = 2.0 * (kW + 1);
      for (int j = std::max(0, i - kW); j < i; ++j)
        band[i * (kW + 1) + (i - j)] = u(rng);
    }
  }
  std::vector<double> band, b;
};

bool LeftLooking(int n, int w, double* a, double* x) {
  auto at = [&](int i, int j) -> double& { return a[i * (w + 1) + (i - j)]; };
  for (int j = 0; j < n; ++j) {
    double s = at(j, j);
    for (int k = std::max(0, j - w); k < j; ++k) s -= at(j, k) * at(j, k);
    if (!(s > 0.0)) return false;
    const double d = std::sqrt(s);
    at(j, j) = d;
    for (int i = j + 1; i <= std::min(n - 1, j + w); ++i) {
      double t = at(i, j);
      for (int k = std::max(0, i - w); k < j; ++k) t -= at(i, k) * at(j, k);
      at(i, j) = t / d;
    }
  }
  for (int i = 0; i < n; ++i) {
    double s = x[i];
    for (int k = std::max(0, i - w); k < i; ++k) s -= at(i, k) * x[k];
    x[i] = s / at(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = x[i];
    for (int k = i + 1; k <= std::min(n - 1, i + w); ++k) s -= at(k, i) * x[k];
    x[i] = s / at(i, i);
  }
  return true;
}

// A variant that rounds differently: one reciprocal per column instead of w
// divisions, and L^T x = y by columns (each x_k taken off the w entries above
// it as soon as it is final), which shortens the chain of dependent
// operations per unknown from w + 1 to 2.
bool ShortChains(int n, int w, double* a, double* x) {
  const int w1 = w + 1;
  double l[64];
  for (int j = 0; j < n; ++j) {
    double* rj = a + j * w1;
    if (!(rj[0] > 0.0)) return false;
    const double d = std::sqrt(rj[0]);
    rj[0] = d;
    const double inv = 1.0 / d;
    const int count = std::min(n - 1, j + w) - j;
    for (int t = 1; t <= count; ++t) {
      double& lij = a[(j + t) * w1 + t];
      lij *= inv;
      l[t - 1] = lij;
    }
    for (int t = 1; t <= count; ++t) {
      double* ri = a + (j + t) * w1 + t;
      const double li = l[t - 1];
      for (int u = 1; u <= t; ++u) ri[-u] -= li * l[u - 1];
    }
  }
  for (int i = 0; i < n; ++i) {
    x[i] /= a[i * w1];
    const int count = std::min(n - 1, i + w) - i;
    for (int t = 1; t <= count; ++t) x[i + t] -= a[(i + t) * w1 + t] * x[i];
  }
  for (int k = n - 1; k >= 0; --k) {
    x[k] /= a[k * w1];
    const int first = std::max(0, k - w);
    for (int i = first; i < k; ++i) x[i] -= a[k * w1 + (k - i)] * x[k];
  }
  return true;
}

void BM_BandedCholesky_ShortChains(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const BandSystem sys(n);
  std::vector<double> band(sys.band.size()), x(n);
  for (auto _ : state) {
    std::copy(sys.band.begin(), sys.band.end(), band.begin());
    std::copy(sys.b.begin(), sys.b.end(), x.begin());
    benchmark::DoNotOptimize(ShortChains(n, kW, band.data(), x.data()));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_BandedCholesky_ShortChains)->Arg(81)->Arg(241)->Arg(1597);

void BM_BandedCholesky_HandWritten(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const BandSystem sys(n);
  std::vector<double> band(sys.band.size()), x(n);
  for (auto _ : state) {
    std::copy(sys.band.begin(), sys.band.end(), band.begin());
    std::copy(sys.b.begin(), sys.b.end(), x.begin());
    benchmark::DoNotOptimize(SolveBandedCholesky(n, kW, band.data(), x.data()));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_BandedCholesky_HandWritten)->Arg(81)->Arg(241)->Arg(1597);

void BM_BandedCholesky_LeftLooking(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const BandSystem sys(n);
  std::vector<double> band(sys.band.size()), x(n);
  for (auto _ : state) {
    std::copy(sys.band.begin(), sys.band.end(), band.begin());
    std::copy(sys.b.begin(), sys.b.end(), x.begin());
    benchmark::DoNotOptimize(LeftLooking(n, kW, band.data(), x.data()));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_BandedCholesky_LeftLooking)->Arg(81)->Arg(241)->Arg(1597);

#ifdef TEBVS_BENCH_LAPACK
// LAPACK's upper band: column j holds A(j - kd .. j, j), the row j of the
// lower band reversed.
void BM_BandedCholesky_Lapack(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const BandSystem sys(n);
  const int kd = kW, ldab = kW + 1, nrhs = 1;
  std::vector<double> ab(sys.band.size()), x(n);
  for (auto _ : state) {
    for (int j = 0; j < n; ++j) {
      const double* row = &sys.band[j * (kW + 1)];
      double* col = &ab[j * ldab];
      for (int d = 0; d <= kW; ++d) col[kW - d] = row[d];
    }
    std::copy(sys.b.begin(), sys.b.end(), x.begin());
    int info = 0;
    dpbtrf_("U", &n, &kd, ab.data(), &ldab, &info);
    if (info == 0)
      dpbtrs_("U", &n, &kd, &nrhs, ab.data(), &ldab, x.data(), &n, &info);
    benchmark::DoNotOptimize(info);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_BandedCholesky_Lapack)->Arg(81)->Arg(241)->Arg(1597);
#endif

}  // namespace
}  // namespace tebvs

BENCHMARK_MAIN();
