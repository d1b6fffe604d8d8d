#include "sim/laser.h"

#include <algorithm>
#include <cmath>

#include "collision/scene.h"

namespace tebvs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Cross(const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; }

// Ray o + t d against the segment a b: the t >= 0 of the crossing, or +inf.
double RaySegment(const Vec2& o, const Vec2& d, const Vec2& a, const Vec2& b) {
  const Vec2 e{b.x - a.x, b.y - a.y};
  const double den = Cross(d, e);
  if (std::abs(den) < 1e-15)
    return kInf;  // parallel (a touching ray is
                  // caught by the end circles)
  const Vec2 ao{a.x - o.x, a.y - o.y};
  const double t = Cross(ao, e) / den;
  const double u = Cross(ao, d) / den;
  if (t < 0.0 || u < 0.0 || u > 1.0) return kInf;
  return t;
}

// Ray o + t d against the circle (c, r): the first t >= 0 on it, or +inf.
double RayCircle(const Vec2& o, const Vec2& d, const Vec2& c, double r) {
  const Vec2 oc{c.x - o.x, c.y - o.y};
  const double b = oc.x * d.x + oc.y * d.y;
  const double disc = b * b - (oc.x * oc.x + oc.y * oc.y - r * r);
  if (disc < 0.0) return kInf;
  const double s = std::sqrt(disc);
  if (b - s >= 0.0) return b - s;
  if (b + s >= 0.0) return 0.0;  // inside
  return kInf;
}

bool InsidePolygon(const Vec2& p, const std::vector<Vec2>& v) {
  const size_t n = v.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    if (Cross(Vec2{b.x - a.x, b.y - a.y}, Vec2{p.x - a.x, p.y - a.y}) < 0.0)
      return false;  // counter-clockwise: inside is on the left
  }
  return true;
}

}  // namespace

double RayCast(const Vec2& o, const Vec2& d, const ConvexShape& shape) {
  const std::vector<Vec2>& v = shape.vertices;
  const double r = shape.radius;
  if (v.empty()) return kInf;
  if (v.size() >= 3 && InsidePolygon(o, v)) return 0.0;
  double best = kInf;
  if (r > 0.0) {
    for (const Vec2& c : v) best = std::min(best, RayCircle(o, d, c, r));
  }
  if (v.size() == 1) return best;
  const size_t edges = v.size() == 2 ? 1 : v.size();
  for (size_t i = 0; i < edges; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    if (r == 0.0) {
      best = std::min(best, RaySegment(o, d, a, b));
      continue;
    }
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len == 0.0) continue;
    const Vec2 n{(b.y - a.y) / len * r, -(b.x - a.x) / len * r};
    for (double sign : {1.0, -1.0}) {
      const Vec2 a2{a.x + sign * n.x, a.y + sign * n.y};
      const Vec2 b2{b.x + sign * n.x, b.y + sign * n.y};
      best = std::min(best, RaySegment(o, d, a2, b2));
    }
  }
  // Inside the swept band of an edge (between its offset segments).
  if (best > 0.0 && r > 0.0) {
    for (size_t i = 0; i < edges; ++i) {
      using geometry_internal::P2;
      const Vec2& a = v[i];
      const Vec2& b = v[(i + 1) % v.size()];
      if (geometry_internal::SegmentDistance2(P2<double>{o.x, o.y},
                                              P2<double>{a.x, a.y},
                                              P2<double>{b.x, b.y}) <= r * r)
        return 0.0;
    }
  }
  return best;
}

LaserScan Scan(const SimulationOptions& sim, const CollisionScene* scene,
               const Pose2& pose, double t, std::mt19937_64* rng) {
  LaserScan scan;
  scan.origin = pose;
  scan.range_max = sim.laser_range_max;
  const int n = sim.laser_beams;
  const double fov = sim.laser_fov;
  const bool full = fov >= 2.0 * kPi - 1e-9;
  scan.angle_min = n > 1 ? -0.5 * fov : 0.0;
  scan.angle_increment = n > 1 ? fov / (full ? n : n - 1) : 0.0;
  std::vector<double> exact(n, kInf);
  std::vector<Vec2> dirs(n);
  for (int i = 0; i < n; ++i) {
    const double th = pose.theta() + scan.Angle(i);
    dirs[i] = Vec2{std::cos(th), std::sin(th)};
  }
  if (scene) {
    std::vector<int> ids;
    scene->Query(pose.x(), pose.y(), sim.laser_range_max, t, &ids);
    const Vec2 o = pose.position();
    ConvexShape scratch;
    for (int id : ids) {
      ConvexShape shape = scene->ShapeAt(id, t, &scratch);
      if (shape.vertices.size() == 1 && shape.radius <= 0.0)
        shape.radius = kLaserPointRadius;
      // The beams that can reach the shape: those within its bounding
      // circle's angular window.
      Vec2 c{0.0, 0.0};
      for (const Vec2& p : shape.vertices) {
        c.x += p.x / shape.vertices.size();
        c.y += p.y / shape.vertices.size();
      }
      double rad = 0.0;
      for (const Vec2& p : shape.vertices)
        rad = std::max(rad, std::hypot(p.x - c.x, p.y - c.y));
      rad += shape.radius;
      const double dist = std::hypot(c.x - o.x, c.y - o.y);
      if (dist - rad > sim.laser_range_max) continue;
      if (dist <= rad || n == 1) {  // around the laser: every beam
        for (int i = 0; i < n; ++i)
          exact[i] = std::min(exact[i], RayCast(o, dirs[i], shape));
        continue;
      }
      const double centre =
          NormalizeAngle(std::atan2(c.y - o.y, c.x - o.x) - pose.theta());
      const double half = std::asin(rad / dist) + 1e-9;
      // The window [centre - half, centre + half] relative to beam 0, and
      // its copies a turn away (a window across the scan's start or end).
      for (double shift : {-2.0 * kPi, 0.0, 2.0 * kPi}) {
        const double u = centre - half - scan.angle_min + shift;
        // Clamped in double before the cast (a tiny field of view makes
        // the quotients far larger than an int).
        const int first = static_cast<int>(std::clamp(
            std::ceil(u / scan.angle_increment), 0.0, static_cast<double>(n)));
        const int last = static_cast<int>(
            std::clamp(std::floor((u + 2.0 * half) / scan.angle_increment),
                       -1.0, static_cast<double>(n - 1)));
        for (int i = first; i <= last; ++i)
          exact[i] = std::min(exact[i], RayCast(o, dirs[i], shape));
      }
    }
  }
  std::normal_distribution<double> unit(0.0, 1.0);
  scan.ranges.resize(n);
  for (int i = 0; i < n; ++i) {
    // One draw per beam whether it hit or not: a fixed order.
    const double r = exact[i] + unit(*rng) * sim.laser_range_std;
    scan.ranges[i] = exact[i] > sim.laser_range_max || r < sim.laser_range_min
                         ? kInf
                         : std::min(r, sim.laser_range_max);
  }
  return scan;
}

}  // namespace tebvs
