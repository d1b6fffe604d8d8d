// Helpers for the cost-term tests: evaluate a CostFunction, check its Jacobians
// against numeric differentiation (ceres::GradientChecker), draw random
// segments.
#ifndef TEBVS_TEST_COSTS_COST_TEST_UTIL_H_
#define TEBVS_TEST_COSTS_COST_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "ceres/cost_function.h"

namespace tebvs::testing {

using Params = std::vector<std::vector<double>>;

inline std::vector<double> Evaluate(const ceres::CostFunction& cost,
                                    const Params& params) {
  std::vector<const double*> ptrs;
  for (const auto& p : params) ptrs.push_back(p.data());
  std::vector<double> r(cost.num_residuals());
  EXPECT_TRUE(cost.Evaluate(ptrs.data(), r.data(), nullptr));
  return r;
}

// True if the analytic (autodiff) Jacobians match central differences: |J -
// J_num| <= 1e-6 (1 + |J_num|) per entry, step 1e-6 (1 + |x|).
// (ceres::GradientChecker of the packaged Ceres 2.1 uses Ridders' extrapolation
// from a 1% step, which disagreed with both autodiff and plain central
// differences on functions linear in the perturbed parameter; see
// docs/design.md.)
inline ::testing::AssertionResult JacobiansMatchNumeric(
    const ceres::CostFunction& cost, const Params& params) {
  const int m = cost.num_residuals();
  Params p = params;
  std::vector<const double*> ptrs;
  std::vector<std::vector<double>> jac(p.size());
  std::vector<double*> jptrs;
  for (size_t k = 0; k < p.size(); ++k) {
    ptrs.push_back(p[k].data());
    jac[k].resize(m * p[k].size());
    jptrs.push_back(jac[k].data());
  }
  std::vector<double> r(m), rp(m), rm(m);
  if (!cost.Evaluate(ptrs.data(), r.data(), jptrs.data())) {
    return ::testing::AssertionFailure() << "Evaluate failed";
  }
  for (size_t k = 0; k < p.size(); ++k) {
    for (size_t j = 0; j < p[k].size(); ++j) {
      const double x = p[k][j];
      const double h = 1e-6 * (1.0 + std::abs(x));
      p[k][j] = x + h;
      cost.Evaluate(ptrs.data(), rp.data(), nullptr);
      p[k][j] = x - h;
      cost.Evaluate(ptrs.data(), rm.data(), nullptr);
      p[k][j] = x;
      for (int i = 0; i < m; ++i) {
        const double num = (rp[i] - rm[i]) / (2 * h);
        const double ana = jac[k][i * p[k].size() + j];
        if (!(std::abs(num - ana) <= 1e-6 * (1.0 + std::abs(num)))) {
          return ::testing::AssertionFailure()
                 << "block " << k << " parameter " << j << " residual " << i
                 << ": autodiff " << ana << ", central difference " << num;
        }
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// Random segment a -> b moving roughly forward (|heading change| < 1 rad,
// forward progress clearly positive or negative as asked), away from the kinks
// of sign and angle wrap.
struct Segment {
  std::vector<double> a, b, dt;
};
inline Segment RandomSegment(std::mt19937* rng, bool backwards = false) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Segment s;
  const double th = 2.5 * u(*rng);
  s.a = {3 * u(*rng), 3 * u(*rng), th};
  const double len = 0.1 + 0.3 * (1 + u(*rng));
  const double dir = th + 0.4 * u(*rng) + (backwards ? M_PI : 0.0);
  s.b = {s.a[0] + len * std::cos(dir), s.a[1] + len * std::sin(dir),
         th + 0.5 * u(*rng)};
  s.dt = {0.3 + 0.2 * u(*rng)};
  return s;
}

// Each of `costs` (blocks: pose a, pose b and, with `with_dt`, dt) matches
// numeric differentiation at 200 random segments of `seed`, every second one
// driven backwards.
inline void ExpectJacobiansMatchNumericOnRandomSegments(
    const std::vector<const ceres::CostFunction*>& costs, unsigned seed,
    bool with_dt) {
  std::mt19937 rng(seed);
  for (int i = 0; i < 200; ++i) {
    const Segment s = RandomSegment(&rng, i % 2 == 1);
    for (const ceres::CostFunction* c : costs) {
      EXPECT_TRUE(with_dt ? JacobiansMatchNumeric(*c, {s.a, s.b, s.dt})
                          : JacobiansMatchNumeric(*c, {s.a, s.b}))
          << "segment " << i;
    }
  }
}

}  // namespace tebvs::testing

#endif  // TEBVS_TEST_COSTS_COST_TEST_UTIL_H_
