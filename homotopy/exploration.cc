// Candidate exploration (see homotopy/exploration.h).
#include "homotopy/exploration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "collision/scene.h"
#include "core/geometry.h"

namespace tebvs {
namespace {

double Norm(const Vec2& v) { return std::hypot(v.x, v.y); }
Vec2 Sub(const Vec2& a, const Vec2& b) { return {a.x - b.x, a.y - b.y}; }
double Dot(const Vec2& a, const Vec2& b) { return a.x * b.x + a.y * b.y; }

// Keypoints left and right of each obstacle ahead of the start: beside its
// outline by min_obstacle_dist + obstacle_keypoint_offset along the normal of
// the start-goal line. Also returns the pair of the nearest obstacle.
void AddKeypoints(const ExplorationInput& in, const Vec2& dir,
                  const Vec2& normal, ExplorationGraph* g, int* nearest_u,
                  int* nearest_v) {
  const Vec2 start = in.start.position();
  const double offset =
      in.min_obstacle_dist + in.options->obstacle_keypoint_offset;
  double min_dist = std::numeric_limits<double>::infinity();
  for (const ClassObstacle& o : *in.obstacles) {
    const Vec2 to = Sub(o.position, start);
    const double dist = Norm(to);
    if (dist <= 0 || Dot(to, dir) / dist < 0.1) continue;  // not ahead
    double left = 0.0, right = 0.0;  // extent along +normal and -normal
    for (const Vec2& p : o.outline) {
      const double s = Dot(Sub(p, o.position), normal);
      left = std::max(left, s);
      right = std::max(right, -s);
    }
    left += o.radius + offset;
    right += o.radius + offset;
    const int u = static_cast<int>(g->vertices.size());
    g->vertices.push_back(
        {o.position.x + normal.x * left, o.position.y + normal.y * left});
    g->vertices.push_back(
        {o.position.x - normal.x * right, o.position.y - normal.y * right});
    if (dist < min_dist) {
      min_dist = dist;
      *nearest_u = u;
      *nearest_v = u + 1;
    }
  }
}

void AddSamples(const ExplorationInput& in, const Vec2& dir, const Vec2& normal,
                double dist, ExplorationGraph* g) {
  const HomotopyOptions& o = *in.options;
  const double length = dist * o.roadmap_graph_area_length_scale;
  const double width = o.roadmap_graph_area_width;
  const Vec2 s = in.start.position();
  const double back = 0.5 * (1.0 - o.roadmap_graph_area_length_scale) * dist;
  const Vec2 origin{s.x + back * dir.x - 0.5 * width * normal.x,
                    s.y + back * dir.y - 0.5 * width * normal.y};
  std::mt19937_64 rng(in.seed);
  std::uniform_real_distribution<double> ux(0.0, length), uy(0.0, width);
  for (int i = 0; i < o.roadmap_graph_no_samples; ++i) {
    const double x = ux(rng), y = uy(rng);
    g->vertices.push_back({origin.x + x * dir.x + y * normal.x,
                           origin.y + x * dir.y + y * normal.y});
  }
}

struct Search {
  const ExplorationGraph& g;
  const ExplorationInput& in;
  int wanted;
  int paths = 0;
  std::vector<int> visited;
  std::vector<char> on_path;
  std::vector<CandidatePath> found;
  // The complex signature's table for the graph's vertices (null: a
  // space-time scene), and the windings of the path so far about each
  // obstacle, one row per vertex of `visited`.
  const ComplexSignatureTable* table = nullptr;
  std::vector<long double> windings;
  int extra_left = 0;  // paths still wanted in in.extra_class

  bool Done() const {
    return static_cast<int>(found.size()) >= wanted || paths >= in.max_paths;
  }

  // Pushes `v` on the path (and its windings).
  void Push(int v) {
    if (table != nullptr) {
      const int n = table->num_obstacles();
      const int from = visited.back();
      const size_t row = (visited.size() - 1) * n;
      windings.resize(row + 2 * n);
      for (int l = 0; l < n; ++l)
        windings[row + n + l] =
            windings[row + l] + table->SegmentWinding(from, v, l);
    }
    visited.push_back(v);
  }
  void Pop() {
    visited.pop_back();
    if (table != nullptr)
      windings.resize(visited.size() * table->num_obstacles());
  }

  void Offer() {
    ++paths;
    HomotopySignature sig;
    std::vector<Vec2> points;
    auto path_points = [&] {
      for (int v : visited) points.push_back(g.vertices[v]);
    };
    if (table != nullptr) {
      sig = table->Signature(windings.data() +
                             (visited.size() - 1) * table->num_obstacles());
    } else {
      path_points();
      sig = PathSignature(points, {}, *in.obstacles, *in.options, in.speed);
    }
    if (!sig.Valid()) return;
    const double th = in.options->h_signature_threshold;
    if (extra_left > 0 && SameClass(in.extra_class, sig, th)) {
      --extra_left;
    } else {
      for (const HomotopySignature& k : in.known)
        if (SameClass(k, sig, th)) return;
      for (const CandidatePath& f : found)
        if (SameClass(f.signature, sig, th)) return;
    }
    if (points.empty()) path_points();
    found.push_back({std::move(points), std::move(sig)});
  }

  // teb_local_planner's order: a path to the goal from here first, then the
  // recursion through every other unvisited neighbour.
  void Run() {
    if (Done()) return;
    const int goal = static_cast<int>(g.vertices.size()) - 1;
    const int back = visited.back();
    for (int n : g.edges[back]) {
      if (n != goal) continue;
      Push(n);
      Offer();
      Pop();
      break;
    }
    for (int n : g.edges[back]) {
      if (Done()) return;
      if (n == goal || on_path[n]) continue;
      Push(n);
      on_path[n] = 1;
      Run();
      on_path[n] = 0;
      Pop();
    }
  }
};

}  // namespace

bool SegmentClear(const CollisionScene& scene, const Vec2& a, const Vec2& b,
                  double margin) {
  const Vec2 mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
  const double reach = 0.5 * Norm(Sub(b, a)) + margin;
  std::vector<int> near;
  scene.Query(mid.x, mid.y, reach, 0.0, &near);
  ConvexShape segment;
  segment.vertices = {a, b};
  ConvexShape scratch;
  const double origin[3] = {0.0, 0.0, 0.0};
  for (int i : near) {
    const ConvexShape& shape = scene.ShapeAt(i, 0.0, &scratch);
    if (SignedDistance(origin, segment, shape) < margin) return false;
  }
  return true;
}

ExplorationGraph BuildExplorationGraph(const ExplorationInput& in) {
  ExplorationGraph g;
  const Vec2 s = in.start.position(), e = in.goal.position();
  Vec2 dir = Sub(e, s);
  const double dist = Norm(dir);
  g.vertices.push_back(s);
  if (dist <= 1e-9) {
    g.vertices.push_back(e);
    g.edges.assign(2, {});
    g.edges[0].push_back(1);
    return g;
  }
  dir = {dir.x / dist, dir.y / dist};
  const Vec2 normal{-dir.y, dir.x};
  const HomotopyOptions& o = *in.options;
  int nearest_u = -1, nearest_v = -1;
  if (o.simple_exploration)
    AddKeypoints(in, dir, normal, &g, &nearest_u, &nearest_v);
  else
    AddSamples(in, dir, normal, dist, &g);
  g.vertices.push_back(e);
  const int n = static_cast<int>(g.vertices.size());
  g.edges.assign(n, {});
  const double margin =
      o.simple_exploration ? 0.5 * in.min_obstacle_dist : in.min_obstacle_dist;
  const Vec2 heading{std::cos(in.start.theta()), std::sin(in.start.theta())};
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      const Vec2 d = Sub(g.vertices[j], g.vertices[i]);
      const double len = Norm(d);
      if (len <= 0 || Dot(d, dir) / len <= o.obstacle_heading_threshold)
        continue;  // backwards
      // The nearest obstacle's keypoints only within the start heading.
      if (i == 0 && o.obstacle_heading_threshold > 0 &&
          (j == nearest_u || j == nearest_v) &&
          Dot(d, heading) / len <= o.obstacle_heading_threshold)
        continue;
      if (in.scene != nullptr &&
          !SegmentClear(*in.scene, g.vertices[i], g.vertices[j], margin))
        continue;
      g.edges[i].push_back(j);
    }
  }
  return g;
}

std::vector<CandidatePath> SearchClasses(const ExplorationGraph& graph,
                                         const ExplorationInput& in) {
  const int wanted = in.wanted >= 0 ? in.wanted
                                    : in.options->max_number_classes -
                                          static_cast<int>(in.known.size());
  if (wanted <= 0 || graph.vertices.size() < 2) return {};
  Search s{graph, in, wanted, 0, {}, {}, {}, nullptr, {}, in.extra_wanted};
  const bool moving =
      std::any_of(in.obstacles->begin(), in.obstacles->end(),
                  [](const ClassObstacle& o) { return o.dynamic; });
  std::optional<ComplexSignatureTable> table;
  if (!moving && !in.obstacles->empty()) {
    table.emplace(
        graph.vertices, 0, static_cast<int>(graph.vertices.size()) - 1,
        *in.obstacles,
        ComplexWeights(graph.vertices.front(), graph.vertices.back(),
                       *in.obstacles, in.options->h_signature_prescaler));
    s.table = &*table;
    s.windings.assign(table->num_obstacles(), 0.0L);
  }
  s.visited = {0};
  s.on_path.assign(graph.vertices.size(), 0);
  s.on_path[0] = 1;
  s.Run();
  return std::move(s.found);
}

}  // namespace tebvs
