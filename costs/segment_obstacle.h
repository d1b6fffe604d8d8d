// Clearance between two poses (tebvs; teb_local_planner has no such edge): the
// obstacle terms act at the poses, so a band can pass a small obstacle between
// two poses closer than min_obstacle_dist (reference_B: 0.06 m from a point
// against 0.2, docs/design.md "Clearance between poses"). On a segment a -> b
// and an obstacle whose shape has one vertex c (a point or a circle), with
//   s = clamp(((c - a) . (b - a)) / |b - a|^2, 0, 1)
// the robot's position on the segment nearest c, and the pose there
//   p(s) = (a_xy + s (b_xy - a_xy), th_a + s wrap(th_b - th_a)),
//   g = min_obstacle_dist - d(p(s)) <= 0
// with d the exact signed distance of the footprint at p(s) (core/geometry.h).
// The "clearance" family: TEB-VS splits it with the pose terms. The
// derivatives go through s on segments of kDifferentiatedLength or more (for a
// point robot or a circle footprint d is smallest at an interior s, so d's
// derivative in s is zero there; for a polygon the heading moves with s). On a
// shorter segment s is a constant of them: its slope grows as 1 / |b - a|^2,
// and a polygon footprint's Jacobian on a short turning segment with it (368
// at 1 cm, 3.8e6 at 0.1 mm). Taking s as a constant everywhere drove worse:
// BARN with perception, TEB-VS, 307 failed plans instead of 2 (docs/design.md,
// "Clearance between poses"). Exact for a point or circle robot; for another
// footprint s is where the robot's origin passes nearest, one sample of the
// segment, which can miss where the footprint passes nearest. No inflation
// component (the pose terms carry the buffer) and no obstacle_cost_exponent
// (a linear penalty).
#ifndef TEBVS_COSTS_SEGMENT_OBSTACLE_H_
#define TEBVS_COSTS_SEGMENT_OBSTACLE_H_

#include "core/footprint.h"
#include "core/geometry.h"
#include "core/se2.h"
#include "costs/penalty_spec.h"

namespace tebvs {

struct SegmentObstacleConstraint {
  static constexpr int kNumConstraints = 1;
  static constexpr bool kIsEquality = false;
  // Both read at every evaluation and not copied: they must outlive the
  // constraint. The obstacle is static, with one vertex.
  const Footprint* footprint;   // robot frame
  const ConvexShape* obstacle;  // world frame
  double min_obstacle_dist;     // [m]

  // Below this length [m] s is a constant of the derivatives (above it they
  // go through s).
  static constexpr double kDifferentiatedLength = 0.05;

  // The position of the segment a -> b nearest the obstacle's vertex, as a
  // fraction of the segment in [0, 1] (0.5 for a segment of no length).
  template <typename T>
  T Fraction(const T* a, const T* b) const {
    const double vx = ScalarPart(b[0]) - ScalarPart(a[0]);
    const double vy = ScalarPart(b[1]) - ScalarPart(a[1]);
    const double length2 = vx * vx + vy * vy;
    if (!(length2 > 1e-18)) return T(0.5);
    const Vec2& c = obstacle->vertices[0];
    if (length2 < kDifferentiatedLength * kDifferentiatedLength) {
      const double s =
          ((c.x - ScalarPart(a[0])) * vx + (c.y - ScalarPart(a[1])) * vy) /
          length2;
      return T(s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s));
    }
    const T ex = b[0] - a[0], ey = b[1] - a[1];
    const T len2 = ex * ex + ey * ey;
    T s = ((T(c.x) - a[0]) * ex + (T(c.y) - a[1]) * ey) / len2;
    if (s < T(0)) s = T(0);
    if (s > T(1)) s = T(1);
    return s;
  }

  template <typename T>
  bool operator()(const T* a, const T* b, T* g) const {
    const T s = Fraction(a, b);
    const T p[3] = {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]),
                    a[2] + s * NormalizeAngle(b[2] - a[2])};
    g[0] = T(min_obstacle_dist) - footprint->SignedDistanceTo(p, *obstacle);
    return true;
  }
};

// Blocks: pose a, pose b (3 each).
ceres::CostFunction* CreateSegmentObstaclePenalty(
    const SegmentObstacleConstraint& c, const PenaltySpec<1>& spec);

}  // namespace tebvs

#endif  // TEBVS_COSTS_SEGMENT_OBSTACLE_H_
