// The per-pose sin / cos cache (core/se2.h, HeadingTrig) that the velocity,
// acceleration, kinematics and forward-drive functors of one TebProblem share:
// residuals and Jacobians with the cache are those without it to the bit, as
// the poses move between evaluations (a stale entry would show here), and the
// cache is filled by the first functor and read by the others.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "ceres/cost_function.h"
#include "costs/acceleration.h"
#include "costs/forward_drive.h"
#include "costs/kinematics.h"
#include "costs/velocity.h"

namespace tebvs {
namespace {

// Residuals and Jacobians (every parameter block) of `cost` at `blocks`.
std::vector<double> Full(const ceres::CostFunction& cost,
                         const std::vector<double*>& blocks) {
  const int m = cost.num_residuals();
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  int total = m;
  for (int32_t s : sizes) total += m * s;
  std::vector<double> out(total, 0.0);
  std::vector<double*> jac;
  for (size_t k = 0, at = m; k < sizes.size(); at += m * sizes[k], ++k)
    jac.push_back(out.data() + at);
  EXPECT_TRUE(cost.Evaluate(blocks.data(), out.data(), jac.data()));
  return out;
}

bool Bitwise(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(HeadingTrig, CachedFunctorsEqualUncachedOnesToTheBit) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double p[3][3], dt[2] = {0.3, 0.25};
  HeadingTrig trig[3];
  const PenaltySpec<4> s4 = MakeSpec<4>({2, 2, 3, 3}, {0.05, 0.05, 0.05, 0.05});
  const PenaltySpec<1> s1 = MakeSpec<1>({1000}, {0});
  const VelocityConstraint vel{0.3, 0.1, 0.5, false};
  VelocityConstraint vel_c = vel;
  vel_c.trig_a = &trig[0];
  const AccelerationConstraint acc{0.2, 0.4, true};
  AccelerationConstraint acc_c = acc;
  acc_c.trig_a = &trig[0];
  acc_c.trig_b = &trig[1];
  const AccelerationStartConstraint start{0.2, 0.4, 0.1, 0.05, false};
  AccelerationStartConstraint start_c = start;
  start_c.trig_a = &trig[0];
  const AccelerationGoalConstraint goal{0.2, 0.4, 0.0, false};
  AccelerationGoalConstraint goal_c = goal;
  goal_c.trig_a = &trig[1];
  const KinematicsConstraint kin_c{&trig[0], &trig[1]};
  const ForwardDriveConstraint fwd_c{&trig[1]};
  struct Pair {
    std::unique_ptr<ceres::CostFunction> plain, cached;
    std::vector<double*> blocks;
  };
  std::vector<Pair> pairs;
  auto add = [&](ceres::CostFunction* plain, ceres::CostFunction* cached,
                 std::vector<double*> blocks) {
    pairs.push_back({std::unique_ptr<ceres::CostFunction>(plain),
                     std::unique_ptr<ceres::CostFunction>(cached), blocks});
  };
  add(CreateVelocityPenalty(vel, s4), CreateVelocityPenalty(vel_c, s4),
      {p[0], p[1], &dt[0]});
  add(CreateAccelerationPenalty(acc, s4), CreateAccelerationPenalty(acc_c, s4),
      {p[0], p[1], p[2], &dt[0], &dt[1]});
  add(CreateAccelerationStartPenalty(start, s4),
      CreateAccelerationStartPenalty(start_c, s4), {p[0], p[1], &dt[0]});
  add(CreateAccelerationGoalPenalty(goal, s4),
      CreateAccelerationGoalPenalty(goal_c, s4), {p[1], p[2], &dt[1]});
  add(CreateKinematicsPenalty(s1), CreateKinematicsPenalty(kin_c, s1),
      {p[0], p[1]});
  add(CreateForwardDrivePenalty(s1), CreateForwardDrivePenalty(fwd_c, s1),
      {p[1], p[2]});
  for (int trial = 0; trial < 200; ++trial) {
    for (int i = 0; i < 3; ++i) {
      p[i][0] = 0.1 * i + 0.05 * u(rng);
      p[i][1] = 0.05 * u(rng);
      // Every third trial keeps pose 1's heading: the cache is read, not
      // refilled, by the next evaluation.
      if (i != 1 || trial % 3 != 0) p[i][2] = 3.0 * u(rng);
    }
    for (const Pair& q : pairs) {
      // The cached one first and last: it fills the cache, then reads it.
      const std::vector<double> filled = Full(*q.cached, q.blocks);
      const std::vector<double> plain = Full(*q.plain, q.blocks);
      EXPECT_TRUE(Bitwise(filled, plain)) << trial;
      EXPECT_TRUE(Bitwise(Full(*q.cached, q.blocks), plain)) << trial;
    }
    for (int i = 0; i < 3; ++i) {
      if (i == 2) continue;  // pose 2 has no cache in this set
      EXPECT_TRUE(trig[i].valid);
      EXPECT_EQ(trig[i].theta, p[i][2]);
      EXPECT_EQ(trig[i].s, std::sin(p[i][2]));
      EXPECT_EQ(trig[i].c, std::cos(p[i][2]));
    }
  }
}

// -0 and +0 have different sines: the cache keys on the bits, not on ==.
TEST(HeadingTrig, SignedZeroIsADifferentHeading) {
  HeadingTrig t;
  double s, c;
  HeadingSinCos(0.0, &t, &s, &c);
  EXPECT_FALSE(std::signbit(s));
  HeadingSinCos(-0.0, &t, &s, &c);
  EXPECT_TRUE(std::signbit(s));
  EXPECT_EQ(c, 1.0);
}

}  // namespace
}  // namespace tebvs
