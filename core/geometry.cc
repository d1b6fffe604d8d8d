// Convex polygon validation and bounding radii.
#include "core/geometry.h"

#include <algorithm>
#include <limits>

#include "core/options.h"

namespace tebvs {

Status MakeConvexPolygon(std::vector<Vec2> v, const std::string& path,
                         ConvexShape* out) {
  if (v.size() < 3) {
    return InvalidArgumentError(path + ": expected at least 3 vertices, got " +
                                std::to_string(v.size()));
  }
  double area2 = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    area2 += a.x * b.y - b.x * a.y;
  }
  if (std::abs(area2) < 1e-12)
    return InvalidArgumentError(path + ": polygon has zero area");
  if (area2 < 0) std::reverse(v.begin(), v.end());
  // Convex and simple: every turn is a left turn (collinear vertices allowed)
  // and the polygon winds once (the turning angles add up to 2 pi).
  double winding = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    const Vec2& c = v[(i + 2) % v.size()];
    const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    const double dot = (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y);
    if (cross < -1e-12) {
      return InvalidArgumentError(path + ": polygon must be convex (vertex " +
                                  std::to_string((i + 1) % v.size()) +
                                  " turns right)");
    }
    winding += std::atan2(cross, dot);
  }
  if (std::abs(winding - 2 * kPi) > 1e-6) {
    return InvalidArgumentError(path + ": polygon must not intersect itself");
  }
  out->vertices = std::move(v);
  out->radius = 0.0;
  return Status::Ok();
}

DistanceResult SignedDistanceWithWitness(const Pose2& pose,
                                         const ConvexShape& robot,
                                         const ConvexShape& obstacle) {
  using geometry_internal::P2;
  const double c = std::cos(pose.theta()), s = std::sin(pose.theta());
  std::vector<P2<double>> a(robot.vertices.size()), b(obstacle.vertices.size());
  for (size_t i = 0; i < a.size(); ++i) {
    const Vec2& v = robot.vertices[i];
    a[i] = {pose.x() + c * v.x - s * v.y, pose.y() + s * v.x + c * v.y};
  }
  for (size_t i = 0; i < b.size(); ++i)
    b[i] = {obstacle.vertices[i].x, obstacle.vertices[i].y};
  DistanceResult out;
  P2<double> pa{0, 0}, pb{0, 0}, n{1, 0};
  if (geometry_internal::CoresOverlap(a, b)) {
    const double depth =
        geometry_internal::PenetrationDepth(a, b, &pa, &pb, &n);
    out.distance = -depth - robot.radius - obstacle.radius;
    // The robot's deepest point is its support point against n, grown by its
    // radius.
    out.on_robot = {pa.x - robot.radius * n.x, pa.y - robot.radius * n.y};
    out.on_obstacle = {pb.x + obstacle.radius * n.x,
                       pb.y + obstacle.radius * n.y};
    out.normal = {n.x, n.y};
    return out;
  }
  double best = std::numeric_limits<double>::infinity();
  P2<double> q;
  for (const P2<double>& v : a) {
    const double d = geometry_internal::CoreBoundaryDistance2(v, b, &q);
    if (d < best) best = d, pa = v, pb = q;
  }
  for (const P2<double>& v : b) {
    const double d = geometry_internal::CoreBoundaryDistance2(v, a, &q);
    if (d < best) best = d, pa = q, pb = v;
  }
  const double core = std::sqrt(best);
  n = core > 0 ? P2<double>{(pa.x - pb.x) / core, (pa.y - pb.y) / core}
               : P2<double>{1, 0};
  out.distance = core - robot.radius - obstacle.radius;
  out.on_robot = {pa.x - robot.radius * n.x, pa.y - robot.radius * n.y};
  out.on_obstacle = {pb.x + obstacle.radius * n.x,
                     pb.y + obstacle.radius * n.y};
  out.normal = {n.x, n.y};
  return out;
}

double BoundingRadius(const ConvexShape& shape) {
  double r = 0.0;
  for (const Vec2& v : shape.vertices) r = std::max(r, std::hypot(v.x, v.y));
  return r + shape.radius;
}

void ShapeBounds(const ConvexShape& s, double* x0, double* y0, double* x1,
                 double* y1) {
  *x0 = *y0 = std::numeric_limits<double>::infinity();
  *x1 = *y1 = -std::numeric_limits<double>::infinity();
  for (const Vec2& v : s.vertices) {
    *x0 = std::min(*x0, v.x);
    *y0 = std::min(*y0, v.y);
    *x1 = std::max(*x1, v.x);
    *y1 = std::max(*y1, v.y);
  }
  *x0 -= s.radius;
  *y0 -= s.radius;
  *x1 += s.radius;
  *y1 += s.radius;
}

}  // namespace tebvs
