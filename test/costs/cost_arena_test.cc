// CostArena: the storage a plan's problem builds place their constraint
// cost functions in (docs/design.md, "Speed (issue 17)").
#include "costs/cost_arena.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "costs/constraint_forms.h"
#include "costs/velocity.h"

namespace tebvs {
namespace {

TEST(CostArena, AlignsKeepsItsChunksAndKnowsWhatItOwns) {
  CostArena arena;
  std::vector<char*> first;
  // More than one chunk: sizes that do not divide the chunk, odd alignments.
  for (int i = 0; i < 400; ++i) {
    const size_t align = i % 3 == 0 ? 16 : i % 3 == 1 ? 8 : 1;
    char* p = static_cast<char*>(arena.Allocate(200 + i % 7, align));
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % align, 0u);
    EXPECT_TRUE(arena.Owns(p));
    for (char* q : first) EXPECT_NE(p, q);  // no two allocations alike
    first.push_back(p);
  }
  int local = 0;
  EXPECT_FALSE(arena.Owns(&local));
  std::unique_ptr<char[]> heap(new char[64]);
  EXPECT_FALSE(arena.Owns(heap.get()));
  // Larger than a chunk: a chunk of its own.
  char* big = static_cast<char*>(arena.Allocate(3 * CostArena::kChunkBytes, 8));
  EXPECT_TRUE(arena.Owns(big + 3 * CostArena::kChunkBytes - 1));
  // Rewound, the same requests get the same memory again.
  arena.Rewind();
  for (int i = 0; i < 400; ++i) {
    const size_t align = i % 3 == 0 ? 16 : i % 3 == 1 ? 8 : 1;
    EXPECT_EQ(arena.Allocate(200 + i % 7, align), first[i]);
  }
}

// A penalty cost placed in an arena is the heap one: same residuals and
// Jacobians, destroyed in place.
TEST(CostArena, APlacedPenaltyCostEvaluatesAsTheHeapOne) {
  const VelocityConstraint vel{0.4, 0.2, 0.3};
  PenaltySpec<4> spec =
      MakeSpec<4>({1.0, 1.0, 2.0, 2.0}, {0.05, 0.05, 0.05, 0.05});
  std::unique_ptr<ceres::CostFunction> heap(CreateVelocityPenalty(vel, spec));
  CostArena arena;
  spec.arena = &arena;
  ceres::CostFunction* placed = CreateVelocityPenalty(vel, spec);
  EXPECT_TRUE(arena.Owns(placed));
  EXPECT_FALSE(arena.Owns(heap.get()));
  // 0.3 m in 0.25 s: 1.2 m/s against 0.4, an active block.
  const double a[3] = {0.0, 0.0, 0.1}, b[3] = {0.3, 0.05, 0.4}, dt[1] = {0.25};
  const double* params[3] = {a, b, dt};
  auto eval = [&](const ceres::CostFunction& cost) {
    std::vector<double> out(4 + 4 * 7);
    double* jac[3] = {out.data() + 4, out.data() + 16, out.data() + 28};
    EXPECT_TRUE(cost.Evaluate(params, out.data(), jac));
    return out;
  };
  const std::vector<double> want = eval(*heap), got = eval(*placed);
  EXPECT_GT(want[0], 0.0);
  EXPECT_EQ(got, want);
  placed->~CostFunction();
}

}  // namespace
}  // namespace tebvs
