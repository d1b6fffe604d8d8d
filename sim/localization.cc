#include "sim/localization.h"

#include <cmath>
#include <limits>

namespace tebvs {

Pose2 Compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta()), s = std::sin(a.theta());
  return Pose2(a.x() + c * b.x() - s * b.y(), a.y() + s * b.x() + c * b.y(),
               NormalizeAngle(a.theta() + b.theta()));
}

Pose2 Inverse(const Pose2& a) {
  const double c = std::cos(a.theta()), s = std::sin(a.theta());
  return Pose2(-c * a.x() - s * a.y(), s * a.x() - c * a.y(),
               NormalizeAngle(-a.theta()));
}

Vec2 Apply(const Pose2& a, const Vec2& p) {
  const double c = std::cos(a.theta()), s = std::sin(a.theta());
  return Vec2{a.x() + c * p.x - s * p.y, a.y() + s * p.x + c * p.y};
}

Pose2 Between(const Pose2& a, const Pose2& b) { return Compose(Inverse(a), b); }

namespace {
// A fixed odd constant (2^64 / golden ratio) so that the odometry stream is
// not the robot's stream for the same seed.
constexpr uint64_t kStreamMix = 0x9E3779B97F4A7C15ULL;
}  // namespace

OdometryModel::OdometryModel(const SimulationOptions& sim, uint64_t seed)
    : sim_(sim), rng_(seed * kStreamMix + 1) {}

void OdometryModel::Reset(const Pose2& start) {
  odom_ = start;
  estimate_ = Pose2(0.0, 0.0, 0.0);
  std::normal_distribution<double> unit(0.0, 1.0);
  // The stationary law, so the statistics do not depend on the time driven.
  e_s_ = unit(rng_) * sim_.odom_slip_std;
  e_w_ = unit(rng_) * sim_.odom_yaw_slip_std;
  e_b_ = unit(rng_) * sim_.odom_yaw_bias_std;
  corrections_ = 0;
  next_correction_ = sim_.localization_rate > 0
                         ? 1.0 / sim_.localization_rate
                         : std::numeric_limits<double>::infinity();
}

void OdometryModel::Step(const Pose2& from, const Pose2& to, double t) {
  const double dt = sim_.control_period;
  const Pose2 d = Between(from, to);
  const Pose2 slipped(d.x() * (1.0 + e_s_), d.y() * (1.0 + e_s_),
                      d.theta() * (1.0 + e_w_) + e_b_ * dt);
  odom_ = Compose(odom_, slipped);
  // Exact discretisation of the Ornstein-Uhlenbeck process over dt.
  std::normal_distribution<double> unit(0.0, 1.0);
  const double a = std::exp(-dt / sim_.odom_slip_time);
  const double q = std::sqrt(1.0 - a * a);
  e_s_ = a * e_s_ + q * sim_.odom_slip_std * unit(rng_);
  e_w_ = a * e_w_ + q * sim_.odom_yaw_slip_std * unit(rng_);
  e_b_ = a * e_b_ + q * sim_.odom_yaw_bias_std * unit(rng_);
  if (t + 1e-9 >= next_correction_) {
    const Pose2 est(
        to.x() + unit(rng_) * sim_.localization_std,
        to.y() + unit(rng_) * sim_.localization_std,
        NormalizeAngle(to.theta() + unit(rng_) * sim_.localization_yaw_std));
    estimate_ = Compose(est, Inverse(odom_));
    ++corrections_;
    next_correction_ += 1.0 / sim_.localization_rate;
  }
}

}  // namespace tebvs
