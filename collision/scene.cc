// CollisionScene: FCL's dynamic AABB tree over the static obstacles (broad
// phase), exact 2D distances (narrow phase). Static obstacles are baked into
// world coordinates with an identity rotation and a flat box (height 0.1 m) so
// that their AABBs stay tight
// (../shared/docs/dependency-notes.md: rotated or tall shapes get huge AABBs).
#include "collision/scene.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cmath>

#include "collision/occupancy_map.h"

namespace tebvs {

struct CollisionScene::Fcl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  std::vector<int> index;  // object -> obstacle index (user data points here)
  fcl::DynamicAABBTreeCollisionManagerd manager;
};

CollisionScene::CollisionScene() : fcl_(std::make_unique<Fcl>()) {}
CollisionScene::~CollisionScene() = default;

namespace {

ConvexShape FromObstacle(const Obstacle& o) {
  switch (o.type) {
    case Obstacle::Type::kPoint:
      return {{o.position}, 0.0};
    case Obstacle::Type::kCircle:
      return {{o.position}, o.radius};
    case Obstacle::Type::kSegment:
      return {{o.start, o.end}, 0.0};
    case Obstacle::Type::kPolygon: {
      ConvexShape s;
      if (!MakeConvexPolygon(o.vertices, "", &s).ok()) s.vertices = o.vertices;
      return s;
    }
  }
  return {};
}

bool CollectCandidates(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b,
                       void* data) {
  auto* out = static_cast<std::vector<int>*>(data);
  // One of the two is the query object, whose user data is null.
  const void* ud =
      a->getUserData() != nullptr ? a->getUserData() : b->getUserData();
  if (ud != nullptr) out->push_back(*static_cast<const int*>(ud));
  return false;  // keep going: the broad phase alone decides
}

}  // namespace

StatusOr<std::shared_ptr<const CollisionScene>> CollisionScene::BuildIfAny(
    const Problem& problem) {
  if (problem.obstacles.empty() && !problem.map)
    return std::shared_ptr<const CollisionScene>();
  return Build(problem);
}

StatusOr<std::shared_ptr<const CollisionScene>> CollisionScene::Build(
    const Problem& p) {
  std::shared_ptr<CollisionScene> scene(new CollisionScene());
  for (size_t i = 0; i < p.obstacles.size(); ++i) {
    const Obstacle& o = p.obstacles[i];
    SceneObstacle s;
    s.shape = FromObstacle(o);
    // A zero velocity is a static obstacle (in the broad phase, not predicted).
    s.dynamic = o.dynamic && p.config.obstacles.include_dynamic_obstacles &&
                (o.velocity.x != 0.0 || o.velocity.y != 0.0);
    s.velocity = o.velocity;
    s.source = static_cast<int>(i);
    scene->obstacles_.push_back(std::move(s));
  }
  if (p.map) {
    // A map named by its YAML file is read by LoadMapFiles() beforehand (a
    // scene is built from data only).
    if (!p.map->yaml_path.empty())
      return InvalidArgumentError("/map/yaml: the map file is not loaded");
    const OccupancyGrid grid = GridFromSpec(*p.map);
    for (ConvexShape& box :
         OccupiedBoxes(grid, p.config.obstacles.unknown_is_occupied)) {
      scene->obstacles_.push_back({std::move(box), false, {}, -1});
      ++scene->num_map_boxes_;
    }
  }
  scene->BuildBroadPhase();
  return std::shared_ptr<const CollisionScene>(scene);
}

// The broad phase over the static obstacles (and the list of the dynamic
// ones).
void CollisionScene::BuildBroadPhase() {
  Fcl& f = *fcl_;
  f.index.reserve(obstacles_.size());
  std::vector<fcl::CollisionObjectd*> raw;
  double gx0 = std::numeric_limits<double>::infinity(), gy0 = gx0, gx1 = -gx0,
         gy1 = -gx0;
  for (int i = 0; i < size(); ++i) {
    if (obstacles_[i].dynamic) {
      dynamic_.push_back(i);
      continue;
    }
    f.index.push_back(i);
  }
  for (size_t k = 0; k < f.index.size(); ++k) {
    double x0, y0, x1, y1;
    ShapeBounds(obstacles_[f.index[k]].shape, &x0, &y0, &x1, &y1);
    gx0 = std::min(gx0, x0);
    gy0 = std::min(gy0, y0);
    gx1 = std::max(gx1, x1);
    gy1 = std::max(gy1, y1);
    auto box = std::make_shared<fcl::Boxd>(std::max(x1 - x0, 1e-6),
                                           std::max(y1 - y0, 1e-6), 0.1);
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() << 0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0;
    f.objects.push_back(std::make_unique<fcl::CollisionObjectd>(box, tf));
    f.objects.back()->computeAABB();
    f.objects.back()->setUserData(&f.index[k]);
    raw.push_back(f.objects.back().get());
  }
  if (!raw.empty()) {
    f.manager.registerObjects(raw);
    f.manager.setup();
    centre_ = {0.5 * (gx0 + gx1), 0.5 * (gy0 + gy1)};
    extent_ = std::hypot(gx1 - gx0, gy1 - gy0);
  }
}

const ConvexShape& CollisionScene::ShapeAt(int i, double t,
                                           ConvexShape* scratch) const {
  const SceneObstacle& o = obstacles_[i];
  if (!o.dynamic || t == 0.0) return o.shape;
  *scratch = ShapeAt(i, t);
  return *scratch;
}

ConvexShape CollisionScene::ShapeAt(int i, double t) const {
  const SceneObstacle& o = obstacles_[i];
  if (!o.dynamic || t == 0.0) return o.shape;
  ConvexShape s = o.shape;
  for (Vec2& v : s.vertices) {
    v.x += o.velocity.x * t;
    v.y += o.velocity.y * t;
  }
  return s;
}

void CollisionScene::Query(double x, double y, double radius, double t,
                           std::vector<int>* out) const {
  out->clear();
  if (!fcl_->index.empty()) {
    auto box = std::make_shared<fcl::Boxd>(2 * radius, 2 * radius, 0.2);
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() << x, y, 0.0;
    fcl::CollisionObjectd query(box, tf);
    query.computeAABB();
    fcl_->manager.collide(&query, out, CollectCandidates);
  }
  for (int i : dynamic_) {
    double x0, y0, x1, y1;
    ConvexShape moved;
    ShapeBounds(ShapeAt(i, t, &moved), &x0, &y0, &x1, &y1);
    if (x0 <= x + radius && x1 >= x - radius && y0 <= y + radius &&
        y1 >= y - radius) {
      out->push_back(i);
    }
  }
  std::sort(out->begin(), out->end());
}

ClearanceQuery CollisionScene::Clearance(const Footprint& fp, const Pose2& pose,
                                         double t, bool with_witness) const {
  ClearanceQuery best;
  if (obstacles_.empty()) return best;
  std::vector<int> candidates;
  ConvexShape scratch;
  // Grow the query until the nearest candidate is provably the nearest
  // obstacle: any obstacle closer than radius - bounding radius overlaps the
  // query box.
  const double far =
      std::hypot(pose.x() - centre_.x, pose.y() - centre_.y) + extent_ + 1.0;
  for (double radius = fp.bounding_radius + 1.0;; radius *= 2.0) {
    Query(pose.x(), pose.y(), radius, t, &candidates);
    for (int i : candidates) {
      const double d =
          fp.SignedDistanceTo(pose.data(), ShapeAt(i, t, &scratch));
      if (d < best.distance) {
        best.distance = d;
        best.obstacle = i;
      }
    }
    if (best.distance <= radius - fp.bounding_radius) break;
    if (radius > far && (dynamic_.empty() || radius > 1e6)) break;
  }
  if (with_witness && best.obstacle >= 0)
    best.witness =
        fp.SignedDistanceWithWitness(pose, ShapeAt(best.obstacle, t));
  return best;
}

}  // namespace tebvs
