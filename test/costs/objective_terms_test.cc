// Time optimality, shortest path and via-points: the three objective terms.
#include <gtest/gtest.h>

#include "costs/shortest_path.h"
#include "costs/time_optimal.h"
#include "costs/via_point.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

double Cost(const std::vector<double>& r) {
  double c = 0;
  for (double x : r) c += 0.5 * x * x;
  return c;
}

TEST(TimeOptimalCost, CostIsWeightTimesDtSquared) {
  std::unique_ptr<ceres::CostFunction> cost(TimeOptimalCost::Create(1.5));
  EXPECT_NEAR(Cost(Evaluate(*cost, {{0.4}})), 1.5 * 0.16, 1e-12);
  EXPECT_EQ(Evaluate(*cost, {{0.0}})[0], 0.0);
  std::unique_ptr<ceres::CostFunction> zero(TimeOptimalCost::Create(0.0));
  EXPECT_EQ(Evaluate(*zero, {{0.7}})[0], 0.0);
  EXPECT_TRUE(JacobiansMatchNumeric(*cost, {{0.3}}));
}

TEST(ShortestPathCost, CostIsWeightTimesLengthSquared) {
  std::unique_ptr<ceres::CostFunction> cost(ShortestPathCost::Create(0.5));
  EXPECT_NEAR(Cost(Evaluate(*cost, {{0, 0, 0}, {3, 4, 0}})), 0.5 * 25.0, 1e-12);
  for (double x : Evaluate(*cost, {{1, 1, 0}, {1, 1, 2}})) EXPECT_EQ(x, 0.0);
  std::mt19937 rng(8);
  for (int i = 0; i < 100; ++i) {
    const auto s = testing::RandomSegment(&rng);
    EXPECT_TRUE(JacobiansMatchNumeric(*cost, {s.a, s.b}));
  }
}

TEST(ViaPointCost, CostIsWeightTimesDistanceSquared) {
  std::unique_ptr<ceres::CostFunction> cost(ViaPointCost::Create({4, 6}, 2.0));
  EXPECT_NEAR(Cost(Evaluate(*cost, {{1, 2, 0}})), 2.0 * 25.0, 1e-12);
  for (double x : Evaluate(*cost, {{4, 6, 1.0}})) EXPECT_EQ(x, 0.0);
  std::mt19937 rng(9);
  for (int i = 0; i < 100; ++i) {
    EXPECT_TRUE(JacobiansMatchNumeric(*cost, {testing::RandomSegment(&rng).a}));
  }
}

}  // namespace
}  // namespace tebvs
