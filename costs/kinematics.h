// Non-holonomic kinematics of a diff-drive or car-like robot (an equality),
// teb_local_planner's EdgeKinematicsDiffDrive / EdgeKinematicsCarlike first
// component:
//   c = (cos th_a + cos th_b) dy - (sin th_a + sin th_b) dx = 0
// (consecutive poses on one arc of constant curvature). Family "kinematics".
#ifndef TEBVS_COSTS_KINEMATICS_H_
#define TEBVS_COSTS_KINEMATICS_H_

#include "core/se2.h"
#include "costs/penalty_spec.h"

namespace tebvs {

struct KinematicsConstraint {
  static constexpr int kNumConstraints = 1;
  static constexpr bool kIsEquality = true;
  // Poses a's and b's sin / cos (core/se2.h), or none.
  HeadingTrig* trig_a = nullptr;
  HeadingTrig* trig_b = nullptr;

  template <typename T>
  bool operator()(const T* a, const T* b, T* c) const {
    c[0] = NonholonomicResidual(a, b, trig_a, trig_b);
    return true;
  }
};

// Blocks: pose a, pose b (3 each).
ceres::CostFunction* CreateKinematicsPenalty(const PenaltySpec<1>& spec);
ceres::CostFunction* CreateKinematicsPenalty(const KinematicsConstraint& c,
                                             const PenaltySpec<1>& spec);

}  // namespace tebvs

#endif  // TEBVS_COSTS_KINEMATICS_H_
