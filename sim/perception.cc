#include "sim/perception.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "collision/occupancy_map.h"
#include "collision/scene.h"
#include "core/validate.h"
#include "sim/localization.h"

namespace tebvs {
namespace {

// Another fixed odd constant: the laser's stream differs from the robot's
// and odometry's for the same seed.
constexpr uint64_t kLaserStreamMix = 0xD1B54A32D192ED03ULL;

double Cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain: the counter-clockwise hull, collinear points
// dropped.
std::vector<Vec2> ConvexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && Cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// Splits `c` in two along the longer side of its bounding box while that is
// longer than max_extent, appending the pieces to `out`.
void Split(std::vector<Vec2> c, double max_extent,
           std::vector<std::vector<Vec2>>* out) {
  double x0 = c[0].x, x1 = c[0].x, y0 = c[0].y, y1 = c[0].y;
  for (const Vec2& p : c) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  if (c.size() < 2 || std::max(x1 - x0, y1 - y0) <= max_extent) {
    out->push_back(std::move(c));
    return;
  }
  const bool along_x = x1 - x0 >= y1 - y0;
  const double mid = along_x ? 0.5 * (x0 + x1) : 0.5 * (y0 + y1);
  std::vector<Vec2> a, b;
  for (const Vec2& p : c) ((along_x ? p.x : p.y) <= mid ? a : b).push_back(p);
  Split(std::move(a), max_extent, out);
  Split(std::move(b), max_extent, out);
}

Obstacle ShapeOf(const std::vector<Vec2>& c, double resolution) {
  Obstacle o;
  if (c.size() == 1) {
    o.type = Obstacle::Type::kPoint;
    o.position = c[0];
    return o;
  }
  // Principal axis of the cell centres.
  Vec2 m{0.0, 0.0};
  for (const Vec2& p : c) m.x += p.x / c.size(), m.y += p.y / c.size();
  double sxx = 0, sxy = 0, syy = 0;
  for (const Vec2& p : c) {
    sxx += (p.x - m.x) * (p.x - m.x);
    sxy += (p.x - m.x) * (p.y - m.y);
    syy += (p.y - m.y) * (p.y - m.y);
  }
  const double th = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  const Vec2 u{std::cos(th), std::sin(th)};
  double lo = 0, hi = 0, off = 0;
  for (const Vec2& p : c) {
    const double s = (p.x - m.x) * u.x + (p.y - m.y) * u.y;
    const double n = -(p.x - m.x) * u.y + (p.y - m.y) * u.x;
    lo = std::min(lo, s), hi = std::max(hi, s);
    off = std::max(off, std::abs(n));
  }
  std::vector<Vec2> hull =
      off <= 0.5 * resolution + 1e-9 ? std::vector<Vec2>{} : ConvexHull(c);
  if (hull.size() < 3) {
    o.type = Obstacle::Type::kSegment;
    o.start = {m.x + lo * u.x, m.y + lo * u.y};
    o.end = {m.x + hi * u.x, m.y + hi * u.y};
    return o;
  }
  o.type = Obstacle::Type::kPolygon;
  o.vertices = std::move(hull);
  return o;
}

Obstacle Moved(const Pose2& t, Obstacle o) {
  o.position = Apply(t, o.position);
  o.start = Apply(t, o.start);
  o.end = Apply(t, o.end);
  for (Vec2& v : o.vertices) v = Apply(t, v);
  return o;
}

}  // namespace

std::vector<Obstacle> ExtractObstacles(const std::vector<Vec2>& cells,
                                       double resolution, double max_extent) {
  // 8-connected clusters on the grid of cell indices.
  const size_t n = cells.size();
  std::vector<int> label(n, -1);
  std::vector<std::pair<int64_t, int64_t>> idx(n);
  for (size_t k = 0; k < n; ++k)
    idx[k] = {static_cast<int64_t>(std::floor(cells[k].x / resolution)),
              static_cast<int64_t>(std::floor(cells[k].y / resolution))};
  std::vector<size_t> order(n);
  for (size_t k = 0; k < n; ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return idx[a] < idx[b]; });
  auto find = [&](int64_t x, int64_t y) -> long {
    auto it =
        std::lower_bound(order.begin(), order.end(), std::make_pair(x, y),
                         [&](size_t a, const std::pair<int64_t, int64_t>& v) {
                           return idx[a] < v;
                         });
    return it != order.end() && idx[*it] == std::make_pair(x, y)
               ? static_cast<long>(*it)
               : -1;
  };
  std::vector<std::vector<Vec2>> clusters;
  for (size_t s = 0; s < n; ++s) {
    if (label[s] >= 0) continue;
    const int id = static_cast<int>(clusters.size());
    clusters.emplace_back();
    std::vector<size_t> stack{s};
    label[s] = id;
    while (!stack.empty()) {
      const size_t k = stack.back();
      stack.pop_back();
      clusters[id].push_back(cells[k]);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const long m = find(idx[k].first + dx, idx[k].second + dy);
          if (m >= 0 && label[m] < 0) {
            label[m] = id;
            stack.push_back(static_cast<size_t>(m));
          }
        }
      }
    }
  }
  std::vector<std::vector<Vec2>> pieces;
  for (std::vector<Vec2>& c : clusters)
    Split(std::move(c), max_extent, &pieces);
  std::vector<Obstacle> out;
  out.reserve(pieces.size());
  for (const std::vector<Vec2>& c : pieces)
    out.push_back(ShapeOf(c, resolution));
  return out;
}

namespace {
std::optional<OccupancyGrid> StaticMapOf(const Problem& world,
                                         const SimulationOptions& sim) {
  if (!sim.costmap_static_map || !world.map || !world.map->yaml_path.empty())
    return std::nullopt;
  return GridFromSpec(*world.map);
}
}  // namespace

Perception::Perception(const Problem& world,
                       std::shared_ptr<const CollisionScene> truth,
                       uint64_t seed)
    : sim_(world.config.simulation),
      truth_(std::move(truth)),
      costmap_(sim_, StaticMapOf(world, sim_),
               world.config.obstacles.unknown_is_occupied),
      rng_(seed * kLaserStreamMix + 3),
      tracker_(sim_) {}

void Perception::Sense(double t, const Pose2& true_pose,
                       const Pose2& costmap_pose,
                       const Pose2& map_from_costmap) {
  costmap_.UpdateOrigin(costmap_pose.position());
  costmap_.UpdateStatic(map_from_costmap);
  if (t + 1e-9 < next_scan_) return;
  scan_ = Scan(sim_, truth_.get(), true_pose, t, &rng_);
  costmap_.AddScan(*scan_, costmap_pose);
  if (sim_.track_obstacles) tracker_.Update(*scan_, costmap_pose, t);
  next_scan_ += 1.0 / sim_.laser_rate;
  if (next_scan_ <= t) next_scan_ = t + 1.0 / sim_.laser_rate;
}

namespace {

// A cell-built obstacle list within the problem limit (ProblemLimits::
// kMaxObstacles, which a plan refuses beyond): the nearest to `centre` are
// kept. A 10 m window at 0.05 m has 40000 cells; walls of the static layer
// can fill thousands of them.
void KeepNearest(const Vec2& centre, std::vector<Obstacle>* out) {
  const size_t max = ProblemLimits::kMaxObstacles;
  if (out->size() <= max) return;
  auto dist = [&](const Obstacle& o) {
    const Vec2 p = o.vertices.empty() ? o.position : o.vertices.front();
    return std::hypot(p.x - centre.x, p.y - centre.y);
  };
  std::nth_element(
      out->begin(), out->begin() + (max - 1), out->end(),
      [&](const Obstacle& a, const Obstacle& b) { return dist(a) < dist(b); });
  out->resize(max);
}

}  // namespace

std::vector<Obstacle> Perception::ForTeb(const Pose2& planner_from_costmap,
                                         const Pose2& robot, double t) const {
  std::vector<Vec2> cells;
  std::vector<Obstacle> out;
  std::vector<const Track*> moving;
  if (sim_.track_obstacles) {
    const double c = std::cos(planner_from_costmap.theta());
    const double s = std::sin(planner_from_costmap.theta());
    for (const Track& tr : tracker_.tracks()) {
      if (!tr.moving) continue;
      moving.push_back(&tr);
      const double dt = t - tr.last_seen;
      Obstacle o;
      o.type = Obstacle::Type::kCircle;
      o.position =
          Apply(planner_from_costmap, {tr.position.x + tr.velocity.x * dt,
                                       tr.position.y + tr.velocity.y * dt});
      o.radius = tr.radius;
      o.dynamic = true;
      o.velocity = {c * tr.velocity.x - s * tr.velocity.y,
                    s * tr.velocity.x + c * tr.velocity.y};
      // A fit over a short window can give any speed; a plan refuses one
      // beyond ProblemLimits::kMaxSpeed per component (NaN: not moving).
      for (double* v : {&o.velocity.x, &o.velocity.y}) {
        *v = std::isfinite(*v) ? std::clamp(*v, -ProblemLimits::kMaxSpeed,
                                            ProblemLimits::kMaxSpeed)
                               : 0.0;
      }
      out.push_back(o);
    }
  }
  const Vec2 ahead{std::cos(robot.theta()), std::sin(robot.theta())};
  for (const Vec2& c : costmap_.LethalCells()) {
    bool on_track = false;
    for (const Track* tr : moving) {
      const double dt = t - tr->last_seen;
      on_track =
          on_track || std::hypot(c.x - tr->position.x - tr->velocity.x * dt,
                                 c.y - tr->position.y - tr->velocity.y * dt) <=
                          tr->radius + 2.0 * costmap_.resolution();
    }
    if (on_track) continue;
    const Vec2 p = Apply(planner_from_costmap, c);
    const double along =
        (p.x - robot.x()) * ahead.x + (p.y - robot.y()) * ahead.y;
    if (along < -sim_.costmap_obstacles_behind_robot_dist) continue;
    cells.push_back(c);
  }
  if (sim_.extract_obstacles) {
    for (Obstacle& o : ExtractObstacles(cells, costmap_.resolution(),
                                        sim_.extract_cluster_extent))
      out.push_back(Moved(planner_from_costmap, std::move(o)));
    KeepNearest({robot.x(), robot.y()}, &out);
    return out;
  }
  for (const Vec2& c : cells) {
    Obstacle o;
    o.type = Obstacle::Type::kPoint;
    o.position = Apply(planner_from_costmap, c);
    out.push_back(o);
  }
  KeepNearest({robot.x(), robot.y()}, &out);
  return out;
}

std::vector<Obstacle> Perception::ForDwa(
    const Pose2& planner_from_costmap) const {
  const double h = 0.5 * costmap_.resolution();
  std::vector<Obstacle> out;
  for (const Vec2& c : costmap_.LethalCells()) {
    Obstacle o;
    o.type = Obstacle::Type::kPolygon;
    o.vertices = {Apply(planner_from_costmap, {c.x - h, c.y - h}),
                  Apply(planner_from_costmap, {c.x + h, c.y - h}),
                  Apply(planner_from_costmap, {c.x + h, c.y + h}),
                  Apply(planner_from_costmap, {c.x - h, c.y + h})};
    out.push_back(std::move(o));
  }
  // The robot is at the window's centre.
  const double half = 0.5 * costmap_.size() * costmap_.resolution();
  const Vec2 centre = Apply(planner_from_costmap, {costmap_.origin().x + half,
                                                   costmap_.origin().y + half});
  KeepNearest(centre, &out);
  return out;
}

}  // namespace tebvs
