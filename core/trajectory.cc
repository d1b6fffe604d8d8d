// Segment velocities, trajectory points and violations of a band.
#include "core/trajectory.h"

#include <algorithm>
#include <cmath>

namespace tebvs {

double EffectiveMaxVelTrans(const RobotOptions& robot) {
  return robot.max_vel_trans > 0 ? robot.max_vel_trans : robot.max_vel_x;
}

std::vector<SegmentVelocity> SegmentVelocities(const Band& band,
                                               Kinematics kinematics) {
  std::vector<SegmentVelocity> out(band.num_intervals());
  for (int i = 0; i < band.num_intervals(); ++i) {
    const double* a = band.pose(i).data();
    const double* b = band.pose(i + 1).data();
    SegmentVelocity& s = out[i];
    if (kinematics == Kinematics::kOmni) {
      OmniVelocity(a, b, band.dt(i), &s.v, &s.vy, &s.omega);
    } else {
      DiffDriveVelocity(a, b, band.dt(i), &s.v, &s.omega);
    }
  }
  return out;
}

std::vector<TrajectoryPoint> MakeTrajectory(const Band& band,
                                            const Problem& problem) {
  const std::vector<SegmentVelocity> vel =
      SegmentVelocities(band, problem.config.robot.kinematics);
  const std::vector<double> t = band.TimeStamps();
  std::vector<TrajectoryPoint> out(band.num_poses());
  for (int i = 0; i < band.num_poses(); ++i) {
    TrajectoryPoint& p = out[i];
    p.t = t[i];
    p.x = band.pose(i).x();
    p.y = band.pose(i).y();
    p.theta = band.pose(i).theta();
    if (i < band.num_intervals()) {
      p.v = vel[i].v;
      p.vy = vel[i].vy;
      p.omega = vel[i].omega;
    } else if (problem.config.trajectory.free_goal_vel &&
               band.num_intervals() > 0) {
      // A free goal velocity: the band's own at its end.
      p.v = vel[band.num_intervals() - 1].v;
      p.vy = vel[band.num_intervals() - 1].vy;
      p.omega = vel[band.num_intervals() - 1].omega;
    } else {
      p.v = problem.goal.v;
    }
  }
  return out;
}

}  // namespace tebvs
