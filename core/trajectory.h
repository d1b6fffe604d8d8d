// Quantities derived from a band: per-segment velocities, the trajectory with
// time stamps (method.md section 1 formulas, core/se2.h). The limit violations
// come from the term table's functors: teb/violations.h.
#ifndef TEBVS_CORE_TRAJECTORY_H_
#define TEBVS_CORE_TRAJECTORY_H_

#include <vector>

#include "tebvs/core/band.h"
#include "tebvs/core/problem.h"
#include "tebvs/core/result.h"

namespace tebvs {

struct SegmentVelocity {
  double v = 0.0;   // diff-drive / car-like: signed speed; omni: vx in the
                    // segment's frame
  double vy = 0.0;  // omni only
  double omega = 0.0;
};

std::vector<SegmentVelocity> SegmentVelocities(const Band& band,
                                               Kinematics kinematics);

// Time stamps, poses and segment velocities; the last point carries the goal
// velocity.
std::vector<TrajectoryPoint> MakeTrajectory(const Band& band,
                                            const Problem& problem);

// max_vel_trans as used: 0 means max_vel_x.
double EffectiveMaxVelTrans(const RobotOptions& robot);

}  // namespace tebvs

#endif  // TEBVS_CORE_TRAJECTORY_H_
