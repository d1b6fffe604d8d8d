#include "teb/detour.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

#include "collision/scene.h"
#include "core/geometry.h"

namespace tebvs {

double InscribedRadius(const Footprint& footprint) {
  // The depth of the robot frame's origin inside each part; the union holds
  // the largest of those discs.
  const ConvexShape origin{{Vec2{0.0, 0.0}}, 0.0};
  const double at_origin[3] = {0.0, 0.0, 0.0};
  double r = 0.0;
  for (const ConvexShape& part : footprint.parts) {
    r = std::max(r, -SignedDistance(at_origin, origin, part));
  }
  return r;
}

namespace {

using geometry_internal::P2;
using geometry_internal::SegmentDistance2;

// Signed distance from a point to a convex shape (its core swept by its
// radius), without allocating: the grid below needs tens of thousands.
double PointDistance(double x, double y, const ConvexShape& s) {
  const std::vector<Vec2>& v = s.vertices;
  const P2<double> p{x, y};
  if (v.size() == 1) {
    const double dx = x - v[0].x, dy = y - v[0].y;
    return std::sqrt(dx * dx + dy * dy) - s.radius;
  }
  double best = std::numeric_limits<double>::infinity();
  bool inside = v.size() >= 3;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    if (v.size() == 2 && i == 1) break;
    best = std::min(
        best, SegmentDistance2(p, P2<double>{a.x, a.y}, P2<double>{b.x, b.y}));
    // Counter-clockwise: inside is left of every edge.
    if ((b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x) < 0) inside = false;
  }
  const double d = std::sqrt(best);
  return (inside ? -d : d) - s.radius;
}

struct Near {
  const ConvexShape* shape;
  double x0, y0, x1, y1;  // its bounding box, radius included
};

// Smallest exact signed distance between the segment a-b and the shapes whose
// boxes come within `reach` of it (infinite if none does).
double SegmentClearance(const std::vector<Near>& shapes, const Vec2& a,
                        const Vec2& b, double reach) {
  const ConvexShape segment{{a, b}, 0.0};
  const double identity[3] = {0.0, 0.0, 0.0};
  const double sx0 = std::min(a.x, b.x) - reach,
               sx1 = std::max(a.x, b.x) + reach;
  const double sy0 = std::min(a.y, b.y) - reach,
               sy1 = std::max(a.y, b.y) + reach;
  double best = std::numeric_limits<double>::infinity();
  for (const Near& s : shapes) {
    if (s.x1 < sx0 || s.x0 > sx1 || s.y1 < sy0 || s.y0 > sy1) continue;
    best = std::min(best, SignedDistance(identity, segment, *s.shape));
  }
  return best;
}

// The static obstacles that can come within `reach` of the box [x0, x1] x
// [y0, y1].
std::vector<Near> StaticNear(const CollisionScene& scene, double x0, double y0,
                             double x1, double y1, double reach) {
  std::vector<int> idx;
  scene.Query(0.5 * (x0 + x1), 0.5 * (y0 + y1),
              0.5 * std::max(x1 - x0, y1 - y0) + reach, 0.0, &idx);
  std::vector<Near> out;
  for (int i : idx) {
    const SceneObstacle& o = scene.obstacle(i);
    if (o.dynamic) continue;
    Near n{&o.shape, 0, 0, 0, 0};
    ShapeBounds(o.shape, &n.x0, &n.y0, &n.x1, &n.y1);
    out.push_back(n);
  }
  return out;
}

// One window's grid: where it lies, its cell, the clearance thresholds at
// that cell and the clearance of each cell (capped at `cap`).
struct DetourGrid {
  double x0 = 0, y0 = 0, w = 0, h = 0;
  double res = 0, block = 0, cap = 0;
  int nx = 0, ny = 0;
  std::vector<Near> near;  // the static obstacles within `cap` of the window
  std::vector<float> d;

  // The cell nearest to a point, clamped to the grid.
  int CellOf(const Vec2& p) const {
    const int i =
        std::clamp(static_cast<int>(std::lround((p.x - x0) / res)), 0, nx - 1);
    const int j =
        std::clamp(static_cast<int>(std::lround((p.y - y0) / res)), 0, ny - 1);
    return j * nx + i;
  }
  // The centre of cell c.
  Vec2 Centre(int c) const {
    return Vec2{x0 + (c % nx) * res, y0 + (c / nx) * res};
  }
};

// The window (the line's bounding box plus `margin`) and its cell, coarsened
// until the grid holds at most max_cells cells and the rasterization at most
// max_work cell updates. False if the window is not finite.
bool PlaceWindow(const CollisionScene& scene, const Vec2& start,
                 const Vec2& goal, const DetourOptions& o, double blocked,
                 double wanted, double margin, DetourGrid* g) {
  g->x0 = std::min(start.x, goal.x) - margin;
  g->y0 = std::min(start.y, goal.y) - margin;
  g->w = std::abs(goal.x - start.x) + 2 * margin;
  g->h = std::abs(goal.y - start.y) + 2 * margin;
  const double x0 = g->x0, y0 = g->y0, w = g->w, h = g->h;
  if (!std::isfinite(w) || !std::isfinite(h) || !std::isfinite(x0) ||
      !std::isfinite(y0)) {
    return false;
  }
  double res = o.resolution;
  for (;;) {
    if ((w / res + 1) * (h / res + 1) > o.max_cells) {
      res *= 1.5;
      continue;
    }
    // Thin obstacles (segments, a point robot) must block at least one cell
    // on either side, or a diagonal step could jump them; the grid holds
    // clearances up to one cell beyond that, so that some cells stay free
    // however coarse the cell.
    g->block = std::max(blocked, res);
    g->cap = std::max(wanted, g->block + res);
    const double cap = g->cap;
    g->near = StaticNear(scene, x0, y0, x0 + w, y0 + h, cap);
    double work = 0;
    for (const Near& nb : g->near) {
      work += std::min(w / res, (nb.x1 - nb.x0 + 2 * cap) / res + 2) *
              std::min(h / res, (nb.y1 - nb.y0 + 2 * cap) / res + 2);
    }
    if (work <= o.max_work) break;
    res *= 1.5;
  }
  g->res = res;
  g->nx = static_cast<int>(std::ceil(w / res)) + 1;
  g->ny = static_cast<int>(std::ceil(h / res)) + 1;
  return true;
}

// The grid of clearances, rasterized obstacle by obstacle over the cells
// within reach of it and capped there.
void Rasterize(DetourGrid* g, DetourResult* out) {
  const double x0 = g->x0, y0 = g->y0, res = g->res, cap = g->cap;
  const int nx = g->nx, ny = g->ny;
  g->d.assign(nx * ny, static_cast<float>(cap));
  // Cell index of a coordinate, clamped in double before the conversion.
  auto index = [&](double v, int size) {
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(size - 1)));
  };
  for (const Near& nb : g->near) {
    const ConvexShape* s = nb.shape;
    const double bx0 = nb.x0 + s->radius, by0 = nb.y0 + s->radius;
    const double bx1 = nb.x1 - s->radius, by1 = nb.y1 - s->radius;
    const double reach = s->radius + cap;
    const int i0 = index(std::floor((bx0 - reach - x0) / res), nx);
    const int j0 = index(std::floor((by0 - reach - y0) / res), ny);
    const int i1 = index(std::ceil((bx1 + reach - x0) / res), nx);
    const int j1 = index(std::ceil((by1 + reach - y0) / res), ny);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        float& c = g->d[j * nx + i];
        c = std::min(c, static_cast<float>(
                            PointDistance(x0 + i * res, y0 + j * res, *s)));
      }
    }
    out->cells_evaluated +=
        static_cast<int64_t>(i1 - i0 + 1) * static_cast<int64_t>(j1 - j0 + 1);
  }
}

// A*, 8-connected, from cell s to cell g over the cells clear of `block` (g
// passes regardless), each step weighted up below `wanted`: the parent of each
// reached cell, or false if g cannot be reached.
bool AStar(const DetourGrid& grid, int s, int g, double blocked, double wanted,
           std::vector<int>* parent) {
  const int n = grid.nx * grid.ny, nx = grid.nx, ny = grid.ny;
  const std::vector<float>& d = grid.d;
  const Vec2 gc = grid.Centre(g);
  auto heuristic = [&](int c) {
    const Vec2 p = grid.Centre(c);
    const double dx = p.x - gc.x, dy = p.y - gc.y;
    return std::sqrt(dx * dx + dy * dy);
  };
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  parent->assign(n, -1);
  std::vector<char> closed(n, 0);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  cost[s] = 0;
  open.push({heuristic(s), s});
  const int di[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  const int dj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const int c = open.top().second;
    open.pop();
    if (closed[c]) continue;
    closed[c] = 1;
    if (c == g) return true;
    const int ci = c % nx, cj = c / nx;
    for (int k = 0; k < 8; ++k) {
      const int i = ci + di[k], j = cj + dj[k];
      if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
      const int m = j * nx + i;
      if (closed[m] || (d[m] < grid.block && m != g)) continue;
      const double step = (k < 4 ? 1.0 : std::sqrt(2.0)) * grid.res;
      const double penalty =
          d[m] < wanted ? 1.0 + (wanted - d[m]) / (wanted - blocked) : 1.0;
      const double next = cost[c] + step * penalty;
      if (next < cost[m]) {
        cost[m] = next;
        (*parent)[m] = c;
        open.push({next + heuristic(m), m});
      }
    }
  }
  return false;
}

// The grid path ending at cell g, start and goal exact, then shortened: from
// each kept point the farthest point reachable by a straight segment that
// stays as clear as the grid path between them (or `wanted`), checked exactly.
void ShortenPath(const DetourGrid& grid, const std::vector<int>& parent, int g,
                 const Vec2& start, const Vec2& goal, double blocked,
                 double wanted, DetourResult* out) {
  std::vector<Vec2> raw;
  std::vector<double> raw_d;
  for (int c = g; c != -1; c = parent[c]) {
    raw.push_back(grid.Centre(c));
    raw_d.push_back(grid.d[c]);
  }
  std::reverse(raw.begin(), raw.end());
  std::reverse(raw_d.begin(), raw_d.end());
  raw.front() = start;
  raw.back() = goal;
  auto reachable = [&](size_t a, size_t b) {
    double floor = wanted;
    for (size_t k = a + 1; k < b; ++k) floor = std::min(floor, raw_d[k]);
    floor = std::max(floor, grid.block);
    // Half a cell of slack (the grid path is checked at cell centres), never
    // into the robot's inscribed radius.
    return SegmentClearance(grid.near, raw[a], raw[b], floor) >=
           std::max(floor - 0.5 * grid.res, std::max(blocked, 1e-9));
  };
  out->path.push_back(start);
  size_t i = 0;
  const size_t last = raw.size() - 1;
  while (i < last) {
    // Doubling, then bisection between the last reachable and the first
    // unreachable point (reachability along a path is nearly monotone).
    size_t good = i + 1, bad = last + 1;
    for (size_t step = 2; good < last; step *= 2) {
      const size_t j = std::min(i + step, last);
      if (!reachable(i, j)) {
        bad = j;
        break;
      }
      good = j;
    }
    while (bad <= last && bad - good > 1) {
      const size_t mid = good + (bad - good) / 2;
      if (reachable(i, mid)) {
        good = mid;
      } else {
        bad = mid;
      }
    }
    out->path.push_back(raw[good]);
    i = good;
  }
}

// The search in one window: the line's bounding box plus `margin`.
bool SearchWindow(const CollisionScene& scene, const Vec2& start,
                  const Vec2& goal, const DetourOptions& o, double blocked,
                  double wanted, double margin, DetourResult* out) {
  DetourGrid grid;
  if (!PlaceWindow(scene, start, goal, o, blocked, wanted, margin, &grid)) {
    return false;
  }
  Rasterize(&grid, out);
  // The start and the goal were checked exactly (SearchDetour); their cells
  // pass however close a coarse cell's centre is to an obstacle.
  const int s = grid.CellOf(start), g = grid.CellOf(goal);
  std::vector<int> parent;
  if (!AStar(grid, s, g, blocked, wanted, &parent)) return false;
  ShortenPath(grid, parent, g, start, goal, blocked, wanted, out);
  return true;
}

}  // namespace

DetourResult SearchDetour(const CollisionScene& scene, const Vec2& start,
                          const Vec2& goal, const DetourOptions& o) {
  DetourResult out;
  const double blocked = o.blocked;
  const double wanted = std::max(o.wanted, blocked + 1e-6);
  // Moving obstacles are left to the band's prediction.
  const std::vector<Near> on_line = StaticNear(
      scene, std::min(start.x, goal.x), std::min(start.y, goal.y),
      std::max(start.x, goal.x), std::max(start.y, goal.y), blocked + 1e-3);
  // (A point robot touching an obstacle is blocked too.)
  out.blocked =
      SegmentClearance(on_line, start, goal, blocked) < std::max(blocked, 1e-9);
  if (!out.blocked) return out;
  // From or to a pose in collision there is nothing to search (the band
  // leaves along the signed distance's gradient).
  for (const Near& n : on_line) {
    if (PointDistance(start.x, start.y, *n.shape) < blocked ||
        PointDistance(goal.x, goal.y, *n.shape) < blocked) {
      return out;
    }
  }
  // A window of margin + a quarter of the line's length around it, then one
  // three times as wide (a goal in the next room of a map).
  const double margin =
      o.margin + 0.25 * std::hypot(goal.x - start.x, goal.y - start.y);
  for (double m : {margin, 3.0 * margin}) {
    out.path.clear();
    if (SearchWindow(scene, start, goal, o, blocked, wanted, m, &out)) break;
    out.path.clear();
  }
  return out;
}

std::vector<Vec2> RouteAround(const CollisionScene& scene,
                              const std::vector<Vec2>& path,
                              const DetourOptions& options) {
  std::vector<Vec2> out;
  if (path.empty()) return out;
  out.push_back(path.front());
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const DetourResult d = SearchDetour(scene, path[i], path[i + 1], options);
    if (d.path.size() >= 3) {
      out.insert(out.end(), d.path.begin() + 1, d.path.end());
    } else {
      out.push_back(path[i + 1]);
    }
  }
  return out;
}

}  // namespace tebvs
