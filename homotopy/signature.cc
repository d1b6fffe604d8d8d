// Homotopy signatures (see homotopy/signature.h).
#include "homotopy/signature.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "collision/scene.h"

namespace tebvs {
namespace {

double Dist(const Vec2& a, const Vec2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return Dist(p, {a.x + t * dx, a.y + t * dy});
}

Vec2 Mean(const std::vector<Vec2>& v) {
  Vec2 m;
  for (const Vec2& p : v) {
    m.x += p.x;
    m.y += p.y;
  }
  if (!v.empty()) {
    m.x /= static_cast<double>(v.size());
    m.y /= static_cast<double>(v.size());
  }
  return m;
}

ClassObstacle FromObstacle(const Obstacle& o) {
  ClassObstacle c;
  c.dynamic = o.dynamic;
  c.velocity = o.dynamic ? o.velocity : Vec2{};
  switch (o.type) {
    case Obstacle::Type::kPoint:
      c.position = o.position;
      c.outline = {o.position};
      break;
    case Obstacle::Type::kCircle:
      c.position = o.position;
      c.outline = {o.position};
      c.radius = o.radius;
      break;
    case Obstacle::Type::kSegment:
      c.position = {0.5 * (o.start.x + o.end.x), 0.5 * (o.start.y + o.end.y)};
      c.outline = {o.start, o.end};
      break;
    case Obstacle::Type::kPolygon:
      c.position = Mean(o.vertices);
      c.outline = o.vertices;
      break;
  }
  return c;
}

// Union-find over the map's cell runs.
int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// One ClassObstacle per connected component (8-neighbourhood: touching
// boxes) of the scene's map-cell runs.
void MapComponents(const CollisionScene& scene,
                   std::vector<ClassObstacle>* out) {
  std::vector<int> runs;
  for (int i = 0; i < scene.size(); ++i)
    if (scene.obstacle(i).source < 0) runs.push_back(i);
  if (runs.empty()) return;
  std::vector<int> slot(scene.size(), -1);
  for (size_t k = 0; k < runs.size(); ++k) slot[runs[k]] = static_cast<int>(k);
  std::vector<int> parent(runs.size());
  std::iota(parent.begin(), parent.end(), 0);
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> boxes(runs.size());
  for (size_t k = 0; k < runs.size(); ++k) {
    Box& b = boxes[k];
    ShapeBounds(scene.obstacle(runs[k]).shape, &b.x0, &b.y0, &b.x1, &b.y1);
  }
  std::vector<int> near;
  for (size_t k = 0; k < runs.size(); ++k) {
    const Box& b = boxes[k];
    const double cx = 0.5 * (b.x0 + b.x1), cy = 0.5 * (b.y0 + b.y1);
    const double r = 0.5 * std::hypot(b.x1 - b.x0, b.y1 - b.y0) + 1e-6;
    scene.Query(cx, cy, r, 0.0, &near);
    for (int j : near) {
      const int m = slot[j];
      if (m < 0 || m == static_cast<int>(k)) continue;
      const Box& o = boxes[m];
      const double eps = 1e-6;
      if (o.x0 > b.x1 + eps || o.x1 < b.x0 - eps || o.y0 > b.y1 + eps ||
          o.y1 < b.y0 - eps)
        continue;
      parent[Find(parent, static_cast<int>(k))] = Find(parent, m);
    }
  }
  // Area-weighted centroid per component, then its run nearest to it.
  std::vector<double> area(runs.size(), 0.0), sx(runs.size(), 0.0),
      sy(runs.size(), 0.0);
  for (size_t k = 0; k < runs.size(); ++k) {
    const Box& b = boxes[k];
    const int root = Find(parent, static_cast<int>(k));
    const double a = (b.x1 - b.x0) * (b.y1 - b.y0);
    area[root] += a;
    sx[root] += a * 0.5 * (b.x0 + b.x1);
    sy[root] += a * 0.5 * (b.y0 + b.y1);
  }
  std::vector<int> index(runs.size(), -1);
  std::vector<double> best(runs.size(), 0.0);
  for (size_t k = 0; k < runs.size(); ++k) {
    const int root = Find(parent, static_cast<int>(k));
    const Box& b = boxes[k];
    const Vec2 centroid{sx[root] / area[root], sy[root] / area[root]};
    // The run's point nearest the centroid lies inside the component.
    const Vec2 p{std::clamp(centroid.x, b.x0, b.x1),
                 std::clamp(centroid.y, b.y0, b.y1)};
    const double d = Dist(p, centroid);
    if (index[root] < 0) {
      index[root] = static_cast<int>(out->size());
      out->push_back(ClassObstacle{});
      best[root] = d + 1.0;
    }
    ClassObstacle& c = (*out)[index[root]];
    if (d < best[root]) {
      best[root] = d;
      c.position = p;
    }
    c.outline.push_back({b.x0, b.y0});
    c.outline.push_back({b.x1, b.y0});
    c.outline.push_back({b.x1, b.y1});
    c.outline.push_back({b.x0, b.y1});
  }
}

// The imaginary part of log(z2 - o) - log(z1 - o) of least magnitude, from
// the two arguments.
double ArgDifferenceOf(long double arg2, long double arg1) {
  double diff = static_cast<double>(arg2 - arg1);
  while (diff > kPi) diff -= 2 * kPi;
  while (diff < -kPi) diff += 2 * kPi;
  return diff;
}

struct V3 {
  double x, y, z;
};
V3 Sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 Cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double Dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double Norm(V3 a) { return std::sqrt(Dot(a, a)); }
V3 Scale(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }

// Field of a unit current along the segment s1 -> s2 at r (Biot-Savart,
// without the 1 / 4 pi).
V3 SegmentField(V3 s1, V3 s2, V3 r) {
  const V3 p1 = Sub(s1, r), p2 = Sub(s2, r), s = Sub(s2, s1);
  const double s2n = Dot(s, s);
  const V3 d = Scale(Cross(s, Cross(p1, p2)), 1.0 / s2n);
  const double d2 = Dot(d, d);
  const double n1 = Norm(p1), n2 = Norm(p2);
  if (d2 < 1e-18 || n1 < 1e-12 || n2 < 1e-12) return {0, 0, 0};
  const V3 a = Scale(Cross(d, p2), 1.0 / n2);
  const V3 b = Scale(Cross(d, p1), 1.0 / n1);
  return Scale(Sub(a, b), 1.0 / d2);
}

// How long each obstacle's space-time line is [s] (teb_local_planner: 120).
constexpr double kSkeletonTime = 120.0;
// Integration step along the path in (x, y, t).
constexpr double kSpaceTimeStep = 0.1;

}  // namespace

std::vector<ClassObstacle> ClassObstacles(const Problem& problem,
                                          const CollisionScene* scene,
                                          int max_count) {
  std::vector<ClassObstacle> all;
  for (const Obstacle& o : problem.obstacles) all.push_back(FromObstacle(o));
  if (scene != nullptr) MapComponents(*scene, &all);
  const Vec2 a = problem.start.pose.position(),
             b = problem.goal.pose.position();
  if (static_cast<int>(all.size()) > max_count) {
    std::vector<double> d(all.size());
    for (size_t i = 0; i < all.size(); ++i)
      d[i] = PointSegmentDistance(all[i].position, a, b);
    std::vector<size_t> order(all.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t i, size_t j) { return d[i] < d[j]; });
    order.resize(max_count);
    std::sort(order.begin(), order.end());  // keep the problem's order
    std::vector<ClassObstacle> kept;
    for (size_t i : order) kept.push_back(std::move(all[i]));
    all = std::move(kept);
  }
  return all;
}

bool HomotopySignature::Valid() const {
  if (space_time) {
    for (double v : values)
      if (!std::isfinite(v)) return false;
    return true;
  }
  return std::isfinite(h.real()) && std::isfinite(h.imag());
}

std::vector<double> HomotopySignature::AsVector() const {
  if (space_time) return values;
  return {h.real(), h.imag()};
}

std::vector<std::complex<double>> ComplexWeights(
    const Vec2& start_point, const Vec2& end_point,
    const std::vector<ClassObstacle>& obstacles, double prescaler) {
  using cplx = std::complex<long double>;
  const size_t n = obstacles.size();
  std::vector<std::complex<double>> weights(n);
  if (n == 0) return weights;
  // f0 = prescaler (z - bottom_left)^a (z - top_right)^b with a + b = N - 1,
  // |a - b| <= 1 (Bhattacharya et al.), and teb_local_planner's coarse map
  // box from the start-goal line. With the degree N - 1 the weights A_l sum
  // to the prescaler, so a path round all obstacles on one side differs from
  // one round them on the other (teb_local_planner's degree-2 f0 makes them
  // equal from four obstacles on).
  const int degree = static_cast<int>(n) - 1;
  const int a = (degree + 1) / 2;
  const int b = degree - a;
  const cplx start(start_point.x, start_point.y);
  const cplx end(end_point.x, end_point.y);
  const cplx delta = end - start;
  const cplx normal(-delta.imag(), delta.real());
  cplx bottom_left, top_right;
  if (std::abs(delta) < 3.0L) {
    bottom_left = start + cplx(0, -3);
    top_right = start + cplx(3, 3);
  } else {
    bottom_left = start - normal;
    top_right = start + delta + normal;
  }
  for (size_t l = 0; l < n; ++l) {
    const cplx ol(obstacles[l].position.x, obstacles[l].position.y);
    cplx al = static_cast<long double>(prescaler) *
              std::pow(ol - bottom_left, a) * std::pow(ol - top_right, b);
    for (size_t j = 0; j < n; ++j) {
      if (j == l) continue;
      const cplx diff =
          ol - cplx(obstacles[j].position.x, obstacles[j].position.y);
      if (std::abs(diff) < 0.05L) continue;  // nearly the same point
      al /= diff;
    }
    weights[l] = std::complex<double>(static_cast<double>(al.real()),
                                      static_cast<double>(al.imag()));
  }
  return weights;
}

HomotopySignature ComplexSignature(
    const std::vector<Vec2>& path, const std::vector<ClassObstacle>& obstacles,
    const std::vector<std::complex<double>>& weights) {
  using cplx = std::complex<long double>;
  HomotopySignature sig;
  if (obstacles.empty() || path.size() < 2) return sig;
  const cplx start(path.front().x, path.front().y);
  const cplx end(path.back().x, path.back().y);
  cplx sum = 0;
  for (size_t l = 0; l < obstacles.size(); ++l) {
    const cplx ol(obstacles[l].position.x, obstacles[l].position.y);
    // The path's integral of dz / (z - o_l): the real part telescopes to
    // log|end - o| - log|start - o|; the imaginary part is the winding angle,
    // which differs from the start-end angle by a whole number of turns:
    // both taken exactly, so deformations of one path give the same number
    // to rounding.
    const cplx ds = start - ol, de = end - ol;
    if (std::abs(ds) == 0 || std::abs(de) == 0) continue;
    long double winding = 0;
    // Each point's argument once (it is the next segment's first).
    cplx d1 = cplx(path[0].x, path[0].y) - ol;
    bool zero1 = std::abs(d1) == 0;
    long double arg1 = zero1 ? 0 : std::arg(d1);
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      const cplx d2 = cplx(path[k + 1].x, path[k + 1].y) - ol;
      const bool zero2 = std::abs(d2) == 0;
      const long double arg2 = zero2 ? 0 : std::arg(d2);
      if (!zero1 && !zero2) winding += ArgDifferenceOf(arg2, arg1);
      zero1 = zero2;
      arg1 = arg2;
    }
    const long double base = ArgDifferenceOf(std::arg(de), std::arg(ds));
    const long double turns =
        std::round((winding - base) / (2 * static_cast<long double>(kPi)));
    const cplx log_value(std::log(std::abs(de)) - std::log(std::abs(ds)),
                         base + turns * 2 * static_cast<long double>(kPi));
    sum += cplx(weights[l].real(), weights[l].imag()) * log_value;
  }
  sig.h = std::complex<double>(static_cast<double>(sum.real()),
                               static_cast<double>(sum.imag()));
  return sig;
}

ComplexSignatureTable::ComplexSignatureTable(
    const std::vector<Vec2>& points, int start, int end,
    const std::vector<ClassObstacle>& obstacles,
    const std::vector<std::complex<double>>& weights)
    : num_obstacles_(static_cast<int>(obstacles.size())), weights_(weights) {
  using cplx = std::complex<long double>;
  const size_t n = obstacles.size();
  arg_.assign(points.size() * n, 0);
  zero_.assign(points.size() * n, 0);
  skip_.assign(n, 0);
  log_abs_.assign(n, 0);
  base_.assign(n, 0);
  for (size_t l = 0; l < n; ++l) {
    const cplx ol(obstacles[l].position.x, obstacles[l].position.y);
    for (size_t v = 0; v < points.size(); ++v) {
      const cplx d = cplx(points[v].x, points[v].y) - ol;
      const bool zero = std::abs(d) == 0;
      zero_[v * n + l] = zero;
      arg_[v * n + l] = zero ? 0 : std::arg(d);
    }
    const cplx ds = cplx(points[start].x, points[start].y) - ol;
    const cplx de = cplx(points[end].x, points[end].y) - ol;
    skip_[l] = std::abs(ds) == 0 || std::abs(de) == 0;
    if (skip_[l]) continue;
    log_abs_[l] = std::log(std::abs(de)) - std::log(std::abs(ds));
    base_[l] = ArgDifferenceOf(std::arg(de), std::arg(ds));
  }
}

double ComplexSignatureTable::SegmentWinding(int a, int b, int l) const {
  const size_t n = static_cast<size_t>(num_obstacles_);
  const size_t ia = static_cast<size_t>(a) * n + l;
  const size_t ib = static_cast<size_t>(b) * n + l;
  if (zero_[ia] || zero_[ib]) return 0.0;
  return ArgDifferenceOf(arg_[ib], arg_[ia]);
}

HomotopySignature ComplexSignatureTable::Signature(
    const long double* winding) const {
  using cplx = std::complex<long double>;
  HomotopySignature sig;
  if (num_obstacles_ == 0) return sig;
  cplx sum = 0;
  for (int l = 0; l < num_obstacles_; ++l) {
    if (skip_[l]) continue;
    const long double turns = std::round((winding[l] - base_[l]) /
                                         (2 * static_cast<long double>(kPi)));
    const cplx log_value(log_abs_[l],
                         base_[l] + turns * 2 * static_cast<long double>(kPi));
    sum += cplx(weights_[l].real(), weights_[l].imag()) * log_value;
  }
  sig.h = std::complex<double>(static_cast<double>(sum.real()),
                               static_cast<double>(sum.imag()));
  return sig;
}

HomotopySignature ComplexSignature(const std::vector<Vec2>& path,
                                   const std::vector<ClassObstacle>& obstacles,
                                   double prescaler) {
  if (obstacles.empty() || path.size() < 2) return HomotopySignature{};
  return ComplexSignature(
      path, obstacles,
      ComplexWeights(path.front(), path.back(), obstacles, prescaler));
}

HomotopySignature SpaceTimeSignature(
    const std::vector<Vec2>& path, const std::vector<double>& times,
    const std::vector<ClassObstacle>& obstacles, double speed) {
  HomotopySignature sig;
  sig.space_time = true;
  sig.values.assign(obstacles.size(), 0.0);
  if (path.size() < 2) return sig;
  std::vector<double> t(path.size(), 0.0);
  if (times.size() == path.size()) {
    t = times;
  } else {
    const double v = speed > 0 ? speed : 1.0;
    for (size_t k = 1; k < path.size(); ++k)
      t[k] = t[k - 1] + Dist(path[k - 1], path[k]) / v;
  }
  for (size_t l = 0; l < obstacles.size(); ++l) {
    const ClassObstacle& o = obstacles[l];
    const V3 s1{o.position.x, o.position.y, 0.0};
    const V3 s2{o.position.x + o.velocity.x * kSkeletonTime,
                o.position.y + o.velocity.y * kSkeletonTime, kSkeletonTime};
    double h = 0.0;
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      const V3 p{path[k].x, path[k].y, t[k] - t[0]};
      const V3 q{path[k + 1].x, path[k + 1].y, t[k + 1] - t[0]};
      const V3 dir = Sub(q, p);
      const double len = Norm(dir);
      if (len <= 0) continue;
      // Midpoint rule on steps of at most kSpaceTimeStep.
      const int n =
          std::max(1, static_cast<int>(std::ceil(len / kSpaceTimeStep)));
      const V3 dl = Scale(dir, 1.0 / n);
      for (int i = 0; i < n; ++i) {
        const V3 r{p.x + (i + 0.5) * dl.x, p.y + (i + 0.5) * dl.y,
                   p.z + (i + 0.5) * dl.z};
        h += Dot(SegmentField(s1, s2, r), dl);
      }
    }
    sig.values[l] = h / (4 * kPi);
  }
  return sig;
}

HomotopySignature PathSignature(const std::vector<Vec2>& path,
                                const std::vector<double>& times,
                                const std::vector<ClassObstacle>& obstacles,
                                const HomotopyOptions& options, double speed) {
  const bool moving =
      std::any_of(obstacles.begin(), obstacles.end(),
                  [](const ClassObstacle& o) { return o.dynamic; });
  if (moving) return SpaceTimeSignature(path, times, obstacles, speed);
  return ComplexSignature(path, obstacles, options.h_signature_prescaler);
}

bool SameClass(const HomotopySignature& a, const HomotopySignature& b,
               double threshold) {
  if (a.space_time != b.space_time) return false;
  if (!a.space_time) {
    return std::abs(a.h.real() - b.h.real()) <= threshold &&
           std::abs(a.h.imag() - b.h.imag()) <= threshold;
  }
  if (a.values.size() != b.values.size()) return false;
  for (size_t i = 0; i < a.values.size(); ++i) {
    if (std::abs(a.values[i]) < threshold || std::abs(b.values[i]) < threshold)
      continue;  // far from both: no say
    if ((a.values[i] > 0) != (b.values[i] > 0)) return false;
  }
  return true;
}

}  // namespace tebvs
