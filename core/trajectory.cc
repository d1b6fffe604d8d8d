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
    } else {
      p.v = problem.goal.v;
    }
  }
  return out;
}

namespace {
void Raise(double excess, double* worst) { *worst = std::max(*worst, excess); }
}  // namespace

Violations ComputeViolations(const Band& band, const Problem& problem) {
  Violations out;
  const RobotOptions& r = problem.config.robot;
  const bool omni = r.kinematics == Kinematics::kOmni;
  const std::vector<SegmentVelocity> vel =
      SegmentVelocities(band, r.kinematics);
  const int n = band.num_intervals();
  for (int i = 0; i < n; ++i) {
    const SegmentVelocity& s = vel[i];
    Raise(s.v - r.max_vel_x, &out.velocity);
    Raise(-s.v - r.max_vel_x_backwards, &out.velocity);
    if (omni) {
      Raise(std::abs(s.vy) - r.max_vel_y, &out.velocity);
      Raise(std::hypot(s.v, s.vy) - EffectiveMaxVelTrans(r), &out.velocity);
    }
    Raise(std::abs(s.omega) - r.max_vel_theta, &out.angular_velocity);
    const double* a = band.pose(i).data();
    const double* b = band.pose(i + 1).data();
    if (!omni) Raise(std::abs(NonholonomicResidual(a, b)), &out.kinematics);
    if (r.kinematics == Kinematics::kCarLike) {
      Raise(r.min_turning_radius - TurningRadius(a, b), &out.turning_radius);
    }
  }
  // Accelerations: start (from the measured velocity), between segments, goal
  // (to the goal velocity, zero angular velocity).
  auto accel = [&](const SegmentVelocity& s1, const SegmentVelocity& s2,
                   double dt1, double dt2) {
    Raise(std::abs(Acceleration(s1.v, s2.v, dt1, dt2)) - r.acc_lim_x,
          &out.acceleration);
    if (omni) {
      Raise(std::abs(Acceleration(s1.vy, s2.vy, dt1, dt2)) - r.acc_lim_y,
            &out.acceleration);
    }
    Raise(
        std::abs(Acceleration(s1.omega, s2.omega, dt1, dt2)) - r.acc_lim_theta,
        &out.angular_acceleration);
  };
  if (n > 0) {
    SegmentVelocity start{problem.start.v, problem.start.vy,
                          problem.start.omega};
    SegmentVelocity goal{problem.goal.v, 0.0, 0.0};
    accel(start, vel[0], band.dt(0), band.dt(0));
    for (int i = 0; i + 1 < n; ++i)
      accel(vel[i], vel[i + 1], band.dt(i), band.dt(i + 1));
    accel(vel[n - 1], goal, band.dt(n - 1), band.dt(n - 1));
  }
  return out;
}

}  // namespace tebvs
