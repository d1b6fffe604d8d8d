// Forward drive: no backwards motion along the heading of the segment's first
// pose (teb_local_planner's EdgeKinematicsDiffDrive second component, used with
// epsilon 0):
//   g = -(cos th_a dx + sin th_a dy) <= 0        Family "forward_drive".
#ifndef TEBVS_COSTS_FORWARD_DRIVE_H_
#define TEBVS_COSTS_FORWARD_DRIVE_H_

#include "core/se2.h"
#include "costs/penalty_spec.h"

namespace tebvs {

struct ForwardDriveConstraint {
  static constexpr int kNumConstraints = 1;
  static constexpr bool kIsEquality = false;
  HeadingTrig* trig_a = nullptr;  // pose a's sin / cos (core/se2.h), or none

  template <typename T>
  bool operator()(const T* a, const T* b, T* g) const {
    g[0] = -ForwardProgress(a, b, trig_a);
    return true;
  }
};

// Blocks: pose a, pose b (3 each).
ceres::CostFunction* CreateForwardDrivePenalty(const PenaltySpec<1>& spec);
ceres::CostFunction* CreateForwardDrivePenalty(const ForwardDriveConstraint& c,
                                               const PenaltySpec<1>& spec);

}  // namespace tebvs

#endif  // TEBVS_COSTS_FORWARD_DRIVE_H_
