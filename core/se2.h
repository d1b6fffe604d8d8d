// Pose2 and the SE2 / segment formulas of method.md section 1, templated on the
// scalar so that both double and ceres::Jet pass through. The cost functors in
// costs/ and the violation report in core/ use these same formulas, so a limit
// means the same thing everywhere.
#ifndef TEBVS_CORE_SE2_H_
#define TEBVS_CORE_SE2_H_

#include <array>
#include <cmath>
#include <cstring>

namespace tebvs {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

// A planar pose (x [m], y [m], theta [rad]) stored as three contiguous doubles
// so that a pose is one Ceres parameter block.
class Pose2 {
 public:
  Pose2() = default;
  Pose2(double x, double y, double theta) : v_{x, y, theta} {}
  double x() const { return v_[0]; }
  double y() const { return v_[1]; }
  double theta() const { return v_[2]; }
  double& x() { return v_[0]; }
  double& y() { return v_[1]; }
  double& theta() { return v_[2]; }
  double* data() { return v_.data(); }
  const double* data() const { return v_.data(); }
  Vec2 position() const { return {v_[0], v_[1]}; }

 private:
  std::array<double, 3> v_{};
};

constexpr double kPi = 3.14159265358979323846;

// sin and cos of one pose's heading, kept for the functors of one evaluation:
// about six terms on a pose need them (velocity, acceleration, kinematics,
// forward drive). The first to ask computes them, the others read them while
// the heading keeps the same bits. A TebProblem owns one per pose (single
// threaded, as its evaluation); null: computed every time.
struct HeadingTrig {
  double theta = 0, s = 0, c = 0;
  bool valid = false;
};

inline void HeadingSinCos(double theta, HeadingTrig* trig, double* s,
                          double* c) {
  if (trig != nullptr && trig->valid &&
      std::memcmp(&trig->theta, &theta, sizeof theta) == 0) {
    *s = trig->s;
    *c = trig->c;
    return;
  }
  *s = std::sin(theta);
  *c = std::cos(theta);
  if (trig != nullptr) *trig = {theta, *s, *c, true};
}

// The same for a Jet, as ceres::sin and ceres::cos form it: sin = (s, c v),
// cos = (c, -s v).
template <typename T>
inline void HeadingSinCos(const T& theta, HeadingTrig* trig, T* s, T* c) {
  double sa, ca;
  HeadingSinCos(theta.a, trig, &sa, &ca);
  *s = T(sa, ca * theta.v);
  *c = T(ca, -sa * theta.v);
}

// Wraps an angle to [-pi, pi). Differentiable everywhere except at the wrap
// itself (derivative 1): floor() of a Jet carries no derivative.
template <typename T>
inline T NormalizeAngle(const T& angle) {
  using std::floor;
  const T two_pi(2.0 * kPi);
  return angle - two_pi * floor((angle + T(kPi)) / two_pi);
}

// |(x, y)| with the cone at the origin rounded off inside a radius of
// kNormSmoothing (1e-9 m): value within 5e-10 of the true norm, and finite
// derivatives where poses coincide (rotation in place), where sqrt would give
// NaN Jacobians.
constexpr double kNormSmoothing = 1e-9;
template <typename T>
inline T SafeNorm(const T& x, const T& y) {
  using std::sqrt;
  const T sq = x * x + y * y;
  if (sq > T(kNormSmoothing * kNormSmoothing)) return sqrt(sq);
  return sq / T(2.0 * kNormSmoothing) + T(0.5 * kNormSmoothing);
}

// sqrt(x) for x >= 0 with the same rounding as SafeNorm near 0 (finite
// derivative at 0).
template <typename T>
inline T SafeSqrt(const T& x) {
  using std::sqrt;
  if (x > T(kNormSmoothing * kNormSmoothing)) return sqrt(x);
  return x / T(2.0 * kNormSmoothing) + T(0.5 * kNormSmoothing);
}

// Linear and angular velocity of the segment a -> b of a non-holonomic robot:
//   v = sign(cos(theta_a) dx + sin(theta_a) dy) |d| / dt,  omega = wrap(theta_b
//   - theta_a) / dt.
// The sign is exact (teb_local_planner smooths it with x / (1 + |x|), which
// under-reports speed by 6% on a 0.15 m segment); its derivative is zero almost
// everywhere.
// The value of x without derivatives: x itself, or a Ceres Jet's scalar part
// (core/ does not include Ceres: any type with a member `a`).
inline double ScalarPart(double x) { return x; }
template <typename T>
inline auto ScalarPart(const T& x) -> decltype(x.a) {
  return x.a;
}

// The arc length of a segment of chord length 1 that turns by `turn` (in
// [-pi, pi)) on a circle: (turn / 2) / sin(turn / 2), 1 for a straight
// segment (teb_local_planner's exact_arc_length: |turn * chord / (2 sin(turn /
// 2))|). Near 0 its series 1 + x^2/6 + 7 x^4/360 (x = turn / 2), smooth
// through 0.
template <typename T>
inline T ArcLengthFactor(const T& turn) {
  using std::abs;
  using std::sin;
  const T x = T(0.5) * turn;
  if (abs(x) < T(1e-3)) {
    const T x2 = x * x;
    return T(1.0) + x2 / T(6.0) + T(7.0 / 360.0) * x2 * x2;
  }
  return x / sin(x);
}

// With `exact_arc_length` (teb_local_planner's trajectory.exact_arc_length)
// the speed is the arc length over dt, the chord times ArcLengthFactor, not the
// chord.
template <typename T>
inline void DiffDriveVelocity(const T* a, const T* b, const T& dt, T* v,
                              T* omega, bool exact_arc_length = false,
                              HeadingTrig* trig_a = nullptr) {
  const T dx = b[0] - a[0];
  const T dy = b[1] - a[1];
  // Only the sign of the forward component is used: computed on the values
  // (the same value a Jet's scalar part would hold), without derivatives.
  double s, c;
  HeadingSinCos(ScalarPart(a[2]), trig_a, &s, &c);
  const double forward = c * ScalarPart(dx) + s * ScalarPart(dy);
  const T turn = NormalizeAngle(b[2] - a[2]);
  T speed = SafeNorm(dx, dy) / dt;
  if (exact_arc_length) speed = speed * ArcLengthFactor(turn);
  *v = forward < 0.0 ? -speed : speed;
  *omega = turn / dt;
}

// Velocity of the segment a -> b of a holonomic robot in the frame of pose a.
template <typename T>
inline void OmniVelocity(const T* a, const T* b, const T& dt, T* vx, T* vy,
                         T* omega) {
  using std::cos;
  using std::sin;
  const T dx = b[0] - a[0];
  const T dy = b[1] - a[1];
  const T c = cos(a[2]);
  const T s = sin(a[2]);
  *vx = (c * dx + s * dy) / dt;
  *vy = (-s * dx + c * dy) / dt;
  *omega = NormalizeAngle(b[2] - a[2]) / dt;
}

// Acceleration between two consecutive segments with intervals dt1, dt2:
//   a = 2 (v2 - v1) / (dt1 + dt2).
// At the start and the goal the missing neighbour is the measured start
// velocity or the goal velocity, and the formula is used with dt1 = dt2 (so a =
// (v2 - v1) / dt).
template <typename T>
inline T Acceleration(const T& v1, const T& v2, const T& dt1, const T& dt2) {
  return T(2.0) * (v2 - v1) / (dt1 + dt2);
}

// The non-holonomic kinematics residual of method.md: zero iff a and b lie on
// one arc of constant curvature,  (cos th_a + cos th_b) dy - (sin th_a + sin
// th_b) dx.
template <typename T>
inline T NonholonomicResidual(const T* a, const T* b,
                              HeadingTrig* trig_a = nullptr,
                              HeadingTrig* trig_b = nullptr) {
  const T dx = b[0] - a[0];
  const T dy = b[1] - a[1];
  T sa, ca, sb, cb;
  HeadingSinCos(a[2], trig_a, &sa, &ca);
  HeadingSinCos(b[2], trig_b, &sb, &cb);
  return (ca + cb) * dy - (sa + sb) * dx;
}

// Signed progress of segment a -> b along the heading of a (negative: backwards
// motion).
template <typename T>
inline T ForwardProgress(const T* a, const T* b,
                         HeadingTrig* trig_a = nullptr) {
  T s, c;
  HeadingSinCos(a[2], trig_a, &s, &c);
  return c * (b[0] - a[0]) + s * (b[1] - a[1]);
}

// Turning radius of segment a -> b, |d| / |dtheta| (teb_local_planner's
// approximation of the arc); kStraightTurningRadius for segments that do not
// turn.
constexpr double kStraightTurningRadius = 1e9;
template <typename T>
inline T TurningRadius(const T* a, const T* b) {
  using std::abs;
  const T turn = abs(NormalizeAngle(b[2] - a[2]));
  const T dist = SafeNorm(b[0] - a[0], b[1] - a[1]);
  if (turn * T(kStraightTurningRadius) <= dist)
    return T(kStraightTurningRadius);
  return dist / turn;
}

}  // namespace tebvs

#endif  // TEBVS_CORE_SE2_H_
