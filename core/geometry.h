// Exact 2D signed distance between convex shapes, templated on the scalar so
// that obstacle residuals can differentiate through it (ceres::Jet) and the
// clearance report can use the same code with doubles.
//
// A ConvexShape is a convex core (1 vertex: a point, 2: a segment, >= 3: a
// polygon in counter-clockwise order) grown by `radius`: points, circles,
// segments, capsules, polygons. Signed distance of two shapes = signed distance
// of the cores - both radii, where the cores' signed distance is their
// Euclidean distance when apart and minus the penetration depth when they
// overlap (the depth is the smallest overlap over the separating-axis
// candidates, i.e. the edge normals of both cores, which are the facet normals
// of their Minkowski difference). The derivative is exact wherever the nearest
// feature pair is unique (almost everywhere).
#ifndef TEBVS_CORE_GEOMETRY_H_
#define TEBVS_CORE_GEOMETRY_H_

#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "tebvs/core/se2.h"
#include "tebvs/core/status.h"

namespace tebvs {

struct ConvexShape {
  std::vector<Vec2> vertices;  // counter-clockwise if >= 3
  double radius = 0.0;
};

// Makes a polygon counter-clockwise and checks it: >= 3 vertices, non-zero
// area, convex, not self-intersecting. `path` names it in the message.
Status MakeConvexPolygon(std::vector<Vec2> vertices, const std::string& path,
                         ConvexShape* out);

// Radius of the smallest origin-centred circle containing the shape.
double BoundingRadius(const ConvexShape& shape);

// Axis-aligned bounding box of the shape, its radius included.
void ShapeBounds(const ConvexShape& s, double* x0, double* y0, double* x1,
                 double* y1);

namespace geometry_internal {

template <typename T>
struct P2 {
  T x, y;
};

// A core's vertices, on the stack up to kInline of them (points, segments,
// boxes and the usual footprints: no allocation in a residual's evaluation),
// on the heap beyond.
template <typename T>
class CorePoints {
 public:
  explicit CorePoints(size_t n) : n_(n) {
    if (n > kInline) heap_.resize(n);
    data_ = n > kInline ? heap_.data() : inline_.data();
  }
  CorePoints(const CorePoints&) = delete;
  CorePoints& operator=(const CorePoints&) = delete;
  size_t size() const { return n_; }
  P2<T>& operator[](size_t i) { return data_[i]; }
  const P2<T>& operator[](size_t i) const { return data_[i]; }
  const P2<T>* begin() const { return data_; }
  const P2<T>* end() const { return data_ + n_; }

 private:
  static constexpr size_t kInline = 8;
  std::array<P2<T>, kInline> inline_;
  std::vector<P2<T>> heap_;
  P2<T>* data_ = nullptr;
  size_t n_ = 0;
};

// The scalar of a core's vertices (std::vector<P2<T>> or CorePoints<T>).
template <typename Core>
using CoreScalar = std::decay_t<decltype(std::declval<const Core&>()[0].x)>;

// Squared distance from p to segment ab; the closest point goes to *q when q is
// not null.
template <typename T>
T SegmentDistance2(const P2<T>& p, const P2<T>& a, const P2<T>& b,
                   P2<T>* q = nullptr) {
  const T ex = b.x - a.x, ey = b.y - a.y;
  const T len2 = ex * ex + ey * ey;
  T t = len2 > T(0.0) ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / len2 : T(0.0);
  if (t < T(0.0)) t = T(0.0);
  if (t > T(1.0)) t = T(1.0);
  const T cx = a.x + t * ex, cy = a.y + t * ey;
  if (q != nullptr) *q = {cx, cy};
  const T dx = p.x - cx, dy = p.y - cy;
  return dx * dx + dy * dy;
}

// Squared distance from p to the core (point, segment or polygon boundary); the
// closest point goes to *q when q is not null.
template <typename T, typename Core>
T CoreBoundaryDistance2(const P2<T>& p, const Core& c, P2<T>* q = nullptr) {
  if (c.size() == 1) {
    if (q != nullptr) *q = c[0];
    const T dx = p.x - c[0].x, dy = p.y - c[0].y;
    return dx * dx + dy * dy;
  }
  P2<T> best_q, cand;
  T best = SegmentDistance2(p, c[0], c[1], &best_q);
  for (size_t i = 1; c.size() > 2 && i < c.size(); ++i) {
    const T d = SegmentDistance2(p, c[i], c[(i + 1) % c.size()], &cand);
    if (d < best) {
      best = d;
      best_q = cand;
    }
  }
  if (q != nullptr) *q = best_q;
  return best;
}

template <typename T>
T Cross(const P2<T>& o, const P2<T>& a, const P2<T>& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

template <typename T>
bool SegmentsIntersect(const P2<T>& a, const P2<T>& b, const P2<T>& c,
                       const P2<T>& d) {
  const T d1 = Cross(c, d, a), d2 = Cross(c, d, b), d3 = Cross(a, b, c),
          d4 = Cross(a, b, d);
  return ((d1 > T(0.0) && d2 < T(0.0)) || (d1 < T(0.0) && d2 > T(0.0))) &&
         ((d3 > T(0.0) && d4 < T(0.0)) || (d3 < T(0.0) && d4 > T(0.0)));
}

// Whether p lies inside (or on) the counter-clockwise polygon c.
template <typename T, typename Core>
bool InsidePolygon(const P2<T>& p, const Core& c) {
  if (c.size() < 3) return false;
  for (size_t i = 0; i < c.size(); ++i) {
    if (Cross(c[i], c[(i + 1) % c.size()], p) < T(0.0)) return false;
  }
  return true;
}

// Whether the cores overlap (share a point).
template <typename Core>
bool CoresOverlap(const Core& a, const Core& b) {
  if (InsidePolygon(a[0], b) || InsidePolygon(b[0], a)) return true;
  if (a.size() < 2 || b.size() < 2) return false;
  const size_t na = a.size() == 2 ? 1 : a.size(),
               nb = b.size() == 2 ? 1 : b.size();
  for (size_t i = 0; i < na; ++i) {
    for (size_t j = 0; j < nb; ++j) {
      if (SegmentsIntersect(a[i], a[(i + 1) % a.size()], b[j],
                            b[(j + 1) % b.size()])) {
        return true;
      }
    }
  }
  return false;
}

// Penetration depth of overlapping cores: min over candidate axes of the
// overlap. With `wa`, `wb` not null, the deepest points: A's support point
// along the separating direction n and B's along -n (n points from B into A's
// way out).
template <typename Core, typename T = CoreScalar<Core>>
T PenetrationDepth(const Core& a, const Core& b, P2<T>* wa = nullptr,
                   P2<T>* wb = nullptr, P2<T>* dir = nullptr) {
  using std::sqrt;
  bool have = false;
  T best(0.0);
  auto axes_of = [&](const Core& c) {
    const size_t edges = c.size() == 2 ? 1 : (c.size() >= 3 ? c.size() : 0);
    for (size_t i = 0; i < edges; ++i) {
      const P2<T>& u = c[i];
      const P2<T>& w = c[(i + 1) % c.size()];
      const T nx = w.y - u.y, ny = u.x - w.x;
      const T len = sqrt(nx * nx + ny * ny);
      if (!(len > T(0.0))) continue;
      T amin(0.0), amax(0.0), bmin(0.0), bmax(0.0);
      size_t ia_min = 0, ia_max = 0, ib_min = 0, ib_max = 0;
      for (size_t k = 0; k < a.size(); ++k) {
        const T s = (a[k].x * nx + a[k].y * ny) / len;
        if (k == 0 || s < amin) amin = s, ia_min = k;
        if (k == 0 || s > amax) amax = s, ia_max = k;
      }
      for (size_t k = 0; k < b.size(); ++k) {
        const T s = (b[k].x * nx + b[k].y * ny) / len;
        if (k == 0 || s < bmin) bmin = s, ib_min = k;
        if (k == 0 || s > bmax) bmax = s, ib_max = k;
      }
      const T o1 = amax - bmin, o2 = bmax - amin;
      const bool first = o1 < o2;
      const T overlap = first ? o1 : o2;
      if (!have || overlap < best) {
        best = overlap;
        have = true;
        // o1: A leaves along -n (its deepest point is its max along n); o2:
        // along +n.
        if (wa != nullptr) *wa = a[first ? ia_max : ia_min];
        if (wb != nullptr) *wb = b[first ? ib_min : ib_max];
        if (dir != nullptr)
          *dir =
              first ? P2<T>{-nx / len, -ny / len} : P2<T>{nx / len, ny / len};
      }
    }
  };
  axes_of(a);
  axes_of(b);
  return best;
}

}  // namespace geometry_internal

// The signed distance with its witness points: the nearest points of the two
// shapes when apart; when overlapping, the deepest point of each along
// `normal`, the direction in which moving the robot by |distance| ends the
// overlap. Always distance = (on_robot - on_obstacle) . normal.
struct DistanceResult {
  double distance = 0.0;
  Vec2 on_robot;     // world frame
  Vec2 on_obstacle;  // world frame
  Vec2 normal;       // unit: moving the robot along it increases the distance
};
DistanceResult SignedDistanceWithWitness(const Pose2& pose,
                                         const ConvexShape& robot,
                                         const ConvexShape& obstacle);

// Signed distance between `robot` (in the robot frame, placed at `pose` = x, y,
// theta) and `obstacle` (world frame): > 0 apart, < 0 overlapping (minus the
// penetration depth).
template <typename T>
T SignedDistance(const T* pose, const ConvexShape& robot,
                 const ConvexShape& obstacle) {
  using geometry_internal::P2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  geometry_internal::CorePoints<T> a(robot.vertices.size()),
      b(obstacle.vertices.size());
  if (a.size() == 1 && robot.vertices[0].x == 0.0 &&
      robot.vertices[0].y == 0.0) {
    // A point or circle centred on the pose: its core is the pose's position,
    // the heading does not enter (no sin and cos: x + c 0 - s 0 is x, values
    // and derivatives, for every finite heading and x other than -0).
    a[0] = {pose[0], pose[1]};
  } else {
    const T c = cos(pose[2]), s = sin(pose[2]);
    for (size_t i = 0; i < a.size(); ++i) {
      const Vec2& v = robot.vertices[i];
      a[i] = {pose[0] + c * v.x - s * v.y, pose[1] + s * v.x + c * v.y};
    }
  }
  for (size_t i = 0; i < b.size(); ++i)
    b[i] = {T(obstacle.vertices[i].x), T(obstacle.vertices[i].y)};
  const T radii(robot.radius + obstacle.radius);
  if (geometry_internal::CoresOverlap(a, b)) {
    return -geometry_internal::PenetrationDepth(a, b) - radii;
  }
  // Apart: the nearest pair involves a vertex of one core and a feature of the
  // other.
  T best2 = geometry_internal::CoreBoundaryDistance2(a[0], b);
  for (size_t i = 1; i < a.size(); ++i) {
    const T d = geometry_internal::CoreBoundaryDistance2(a[i], b);
    if (d < best2) best2 = d;
  }
  for (size_t i = 0; i < b.size(); ++i) {
    const T d = geometry_internal::CoreBoundaryDistance2(b[i], a);
    if (d < best2) best2 = d;
  }
  return SafeSqrt(best2) - radii;
}

}  // namespace tebvs

#endif  // TEBVS_CORE_GEOMETRY_H_
