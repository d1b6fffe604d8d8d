// Band initialization, resizing and warm start.
#include "core/band.h"

#include <algorithm>
#include <cmath>

namespace tebvs {

namespace {
constexpr double kRotateThreshold =
    1e-3;  // rad: smaller heading changes need no rotation
double Dist(const Pose2& a, const Pose2& b) {
  return std::hypot(b.x() - a.x(), b.y() - a.y());
}

// Poses a rotation in place by `delta` adds (AppendRotation), as a double so
// that a tiny dt_ref cannot overflow it.
double RotationSteps(double delta, const BandInitOptions& o) {
  if (std::abs(delta) <= kRotateThreshold) return 0.0;
  return std::max(1.0,
                  std::ceil(std::abs(delta) / (o.max_vel_theta * o.dt_ref)));
}

// The options with dt_ref grown until `count(options)` poses fit max_samples
// (or no larger dt_ref helps: rotations and the line take one pose each).
template <typename Count>
BandInitOptions FitMaxSamples(const BandInitOptions& o, Count count) {
  BandInitOptions fit = o;
  const double limit = std::max(2, o.max_samples);
  double n = count(fit);
  if (n <= limit) return fit;
  // The count only falls as dt_ref grows; ceil() rounding can leave it a few
  // poses over, so grow in small steps from the proportional guess.
  fit.dt_ref *= n / limit;
  for (int k = 0; k < 400 && (n = count(fit)) > limit; ++k)
    fit.dt_ref *= std::max(1.02, n / limit);
  return fit;
}

// Poses InitStraight adds with options `f` (before max_samples caps them).
double StraightPoseCount(const Pose2& start, const Pose2& goal,
                         const BandInitOptions& f) {
  const double dx = goal.x() - start.x(), dy = goal.y() - start.y();
  const double dist = std::hypot(dx, dy);
  double n = 1.0;
  if (dist > 1e-9) {
    const double heading = std::atan2(dy, dx);
    n += std::max(1.0, std::ceil(dist / (f.max_vel_x * f.dt_ref)));
    if (f.rotate_in_place) {
      // Backwards initialization turns by less: count the larger turn.
      n += RotationSteps(NormalizeAngle(heading - start.theta()), f) +
           RotationSteps(NormalizeAngle(goal.theta() - heading), f);
    }
  } else {
    n += RotationSteps(NormalizeAngle(goal.theta() - start.theta()), f);
  }
  return n;
}
}  // namespace

BandInitOptions BandInitOptions::From(const PlannerConfig& c) {
  BandInitOptions o;
  o.max_vel_x = c.robot.max_vel_x;
  o.max_vel_theta = c.robot.max_vel_theta;
  o.dt_ref = c.trajectory.dt_ref;
  o.dt_min = c.trajectory.dt_min;
  o.min_samples = c.trajectory.min_samples;
  o.max_samples = c.trajectory.max_samples;
  o.allow_backwards = c.trajectory.allow_init_with_backwards_motion;
  o.rotate_in_place = c.robot.kinematics == Kinematics::kDiffDrive;
  o.interpolate_heading = c.robot.kinematics == Kinematics::kOmni;
  return o;
}

double EstimateDeltaT(const Pose2& a, const Pose2& b, double max_vel_x,
                      double max_vel_theta, double dt_min) {
  const double t_lin = Dist(a, b) / max_vel_x;
  const double t_rot =
      std::abs(NormalizeAngle(b.theta() - a.theta())) / max_vel_theta;
  return std::max({t_lin, t_rot, dt_min});
}

Pose2 Band::Average(const Pose2& a, const Pose2& b) {
  return Pose2(
      0.5 * (a.x() + b.x()), 0.5 * (a.y() + b.y()),
      NormalizeAngle(a.theta() + 0.5 * NormalizeAngle(b.theta() - a.theta())));
}

void Band::AddPose(const Pose2& pose, const BandInitOptions& o) {
  if (!poses_.empty()) {
    dts_.push_back(EstimateDeltaT(poses_.back(), pose, o.max_vel_x,
                                  o.max_vel_theta, o.dt_min));
  }
  poses_.push_back(pose);
}

void Band::AppendRotation(double target_theta, const BandInitOptions& o) {
  const Pose2 from = poses_.back();
  const double delta = NormalizeAngle(target_theta - from.theta());
  if (std::abs(delta) <= kRotateThreshold) return;
  const int steps = static_cast<int>(
      std::min(RotationSteps(delta, o), static_cast<double>(o.max_samples)));
  for (int k = 1; k <= steps; ++k) {
    AddPose(Pose2(from.x(), from.y(),
                  NormalizeAngle(from.theta() + delta * k / steps)),
            o);
  }
}

void Band::EnsureMinSamples(int min_samples) {
  // Split the longest interval until there are enough poses.
  while (num_poses() < min_samples && num_poses() >= 2) {
    const int i = static_cast<int>(std::max_element(dts_.begin(), dts_.end()) -
                                   dts_.begin());
    const double half = 0.5 * dts_[i];
    dts_[i] = half;
    poses_.insert(poses_.begin() + i + 1, Average(poses_[i], poses_[i + 1]));
    dts_.insert(dts_.begin() + i + 1, half);
  }
}

void Band::InitStraight(const Pose2& start, const Pose2& goal,
                        const BandInitOptions& options) {
  const BandInitOptions o =
      FitMaxSamples(options, [&](const BandInitOptions& f) {
        return StraightPoseCount(start, goal, f);
      });
  poses_.clear();
  dts_.clear();
  poses_.push_back(start);
  const double dx = goal.x() - start.x();
  const double dy = goal.y() - start.y();
  const double dist = std::hypot(dx, dy);
  const double step = o.max_vel_x * o.dt_ref;
  if (dist > 1e-9) {
    double heading = std::atan2(dy, dx);
    if (o.allow_backwards &&
        dx * std::cos(start.theta()) + dy * std::sin(start.theta()) < 0) {
      heading = NormalizeAngle(heading + kPi);
    }
    if (o.rotate_in_place) AppendRotation(heading, o);
    const Pose2 from = poses_.back();
    const int n =
        static_cast<int>(std::min(std::max(1.0, std::ceil(dist / step)),
                                  static_cast<double>(o.max_samples)));
    for (int k = 1; k <= n; ++k) {
      const double f = static_cast<double>(k) / n;
      double theta = heading;
      if (!o.rotate_in_place) {
        // Car-like robots keep the start heading on the first pose; omni robots
        // turn gradually from start to goal heading.
        theta = o.interpolate_heading
                    ? NormalizeAngle(
                          start.theta() +
                          f * NormalizeAngle(goal.theta() - start.theta()))
                    : heading;
      }
      if (k == n && !o.rotate_in_place) theta = goal.theta();
      AddPose(Pose2(from.x() + f * dx, from.y() + f * dy, theta), o);
    }
  }
  if (o.rotate_in_place || dist <= 1e-9) AppendRotation(goal.theta(), o);
  // The last pose is the goal exactly.
  if (num_poses() == 1) {
    AddPose(goal, o);
  } else {
    poses_.back() = goal;
    dts_.back() = EstimateDeltaT(poses_[num_poses() - 2], goal, o.max_vel_x,
                                 o.max_vel_theta, o.dt_min);
  }
  EnsureMinSamples(o.min_samples);
}

void Band::InitAlongPath(const Pose2& start, const std::vector<Vec2>& path,
                         const Pose2& goal, const BandInitOptions& options) {
  if (path.size() < 3) {
    InitStraight(start, goal, options);
    return;
  }
  // Rotations in place at the start and the goal take at most a quarter of
  // max_samples; the path's inner points share the rest (every stride-th).
  const double turns = options.rotate_in_place ? 2.0 : 0.0;
  BandInitOptions o = options;
  o.max_samples = std::max(2, options.max_samples / 4);
  o = FitMaxSamples(o, [&](const BandInitOptions& f) {
    return turns * RotationSteps(kPi, f);
  });
  o.max_samples = options.max_samples;
  const double rotation_poses = turns * RotationSteps(kPi, o);
  const double room =
      std::max(1.0, options.max_samples - 2.0 - turns - rotation_poses);
  const size_t inner = path.size() - 2;
  const size_t stride = static_cast<size_t>(
      std::max(1.0, std::ceil(static_cast<double>(inner) / room)));
  poses_.clear();
  dts_.clear();
  poses_.push_back(start);
  for (size_t i = 1; i + 1 < path.size(); i += stride) {
    const Vec2 p = path[i];
    const Vec2 q = path[i + 1];
    double heading = std::atan2(q.y - p.y, q.x - p.x);
    if (o.allow_backwards && i == 1) {
      const Pose2& s = poses_.front();
      if ((p.x - s.x()) * std::cos(s.theta()) +
              (p.y - s.y()) * std::sin(s.theta()) <
          0) {
        heading = NormalizeAngle(heading + kPi);
      }
    }
    if (std::hypot(p.x - poses_.back().x(), p.y - poses_.back().y()) < 1e-6)
      continue;
    if (o.rotate_in_place && num_poses() == 1) {
      AppendRotation(std::atan2(p.y - start.y(), p.x - start.x()), o);
    }
    AddPose(Pose2(p.x, p.y, heading), o);
  }
  if (o.rotate_in_place && num_poses() > 1) {
    const Pose2 last = poses_.back();
    AddPose(Pose2(goal.x(), goal.y(),
                  std::atan2(goal.y() - last.y(), goal.x() - last.x())),
            o);
    AppendRotation(goal.theta(), o);
    poses_.back() = goal;
  } else {
    AddPose(goal, o);
  }
  EnsureMinSamples(o.min_samples);
}

bool Band::AutoResize(double dt_ref, double dt_hysteresis, int min_samples,
                      int max_samples) {
  bool changed = false;
  bool modified = true;
  for (int rep = 0; rep < 100 && modified; ++rep) {
    modified = false;
    for (int i = 0; i < num_intervals(); ++i) {
      if (dts_[i] > dt_ref + dt_hysteresis && num_poses() < max_samples) {
        const double half = 0.5 * dts_[i];
        dts_[i] = half;
        poses_.insert(poses_.begin() + i + 1,
                      Average(poses_[i], poses_[i + 1]));
        dts_.insert(dts_.begin() + i + 1, half);
        modified = true;
      } else if (dts_[i] < dt_ref - dt_hysteresis &&
                 num_poses() > min_samples && num_intervals() > 1) {
        if (i < num_intervals() - 1) {
          // Merge with the next interval, dropping the pose between them.
          dts_[i + 1] += dts_[i];
          dts_.erase(dts_.begin() + i);
          poses_.erase(poses_.begin() + i + 1);
        } else {
          // The last interval ends at the goal, which stays: merge with the one
          // before.
          dts_[i - 1] += dts_[i];
          dts_.erase(dts_.begin() + i);
          poses_.erase(poses_.begin() + i);
        }
        modified = true;
      }
    }
    changed = changed || modified;
  }
  return changed;
}

bool Band::NeedsResize(double dt_ref, double dt_hysteresis, int min_samples,
                       int max_samples) const {
  for (double dt : dts_) {
    if (dt > dt_ref + dt_hysteresis && num_poses() < max_samples) return true;
    if (dt < dt_ref - dt_hysteresis && num_poses() > min_samples &&
        num_intervals() > 1) {
      return true;
    }
  }
  return false;
}

void Band::UpdateStart(const Pose2& new_start, int min_samples,
                       double heading_scale) {
  if (poses_.empty()) return;
  auto dist = [&](const Pose2& p) {
    return std::hypot(
        Dist(new_start, p),
        heading_scale * NormalizeAngle(p.theta() - new_start.theta()));
  };
  double best = dist(poses_[0]);
  int nearest = 0;
  const int lookahead = std::min(num_poses() - min_samples, 10);
  for (int i = 1; i <= lookahead; ++i) {
    const double d = dist(poses_[i]);
    if (d >= best) break;
    best = d;
    nearest = i;
  }
  if (nearest > 0) {
    // Poses 1..nearest are passed; the interval that led to pose `nearest` is
    // the first to keep ending past it, so intervals 0..nearest-1 go.
    poses_.erase(poses_.begin() + 1, poses_.begin() + nearest + 1);
    dts_.erase(dts_.begin(), dts_.begin() + nearest);
  }
  poses_[0] = new_start;
}

void Band::SetGoal(const Pose2& goal) {
  if (!poses_.empty()) poses_.back() = goal;
}

std::vector<double> Band::TimeStamps() const {
  std::vector<double> t(poses_.size(), 0.0);
  for (size_t i = 1; i < poses_.size(); ++i) t[i] = t[i - 1] + dts_[i - 1];
  return t;
}

double Band::Duration() const {
  double sum = 0.0;
  for (double d : dts_) sum += d;
  return sum;
}

}  // namespace tebvs
