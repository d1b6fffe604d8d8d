// Convex polygon validation and bounding radii.
#include "core/geometry.h"

#include <algorithm>

#include "core/options.h"

namespace tebvs {

Status MakeConvexPolygon(std::vector<Vec2> v, const std::string& path, ConvexShape* out) {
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
  if (std::abs(area2) < 1e-12) return InvalidArgumentError(path + ": polygon has zero area");
  if (area2 < 0) std::reverse(v.begin(), v.end());
  // Convex and simple: every turn is a left turn (collinear vertices allowed) and the
  // polygon winds once (the turning angles add up to 2 pi).
  double winding = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    const Vec2& c = v[(i + 2) % v.size()];
    const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    const double dot = (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y);
    if (cross < -1e-12) {
      return InvalidArgumentError(path + ": polygon must be convex (vertex " +
                                  std::to_string((i + 1) % v.size()) + " turns right)");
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

double BoundingRadius(const ConvexShape& shape) {
  double r = 0.0;
  for (const Vec2& v : shape.vertices) r = std::max(r, std::hypot(v.x, v.y));
  return r + shape.radius;
}

}  // namespace tebvs
