// The obstacles of one problem (static, moving, occupied map cells) with an FCL
// broad phase over the static ones, and exact clearance queries. FCL is used
// for the broad phase only: its polytope distances are off by up to 0.4 m as
// packaged (FCL issue #508,
// third_party_notes.md), so every distance is computed exactly in
// 2D (core/geometry.h) and checked against independent computations in
// test/collision/scene_test.cc. A scene is immutable after Build(): planners in
// different threads may query one scene.
#ifndef TEBVS_COLLISION_SCENE_H_
#define TEBVS_COLLISION_SCENE_H_

#include <limits>
#include <memory>
#include <vector>

#include "tebvs/core/footprint.h"
#include "tebvs/core/geometry.h"
#include "tebvs/core/problem.h"
#include "tebvs/core/status.h"

namespace tebvs {

struct SceneObstacle {
  ConvexShape shape;  // world frame at t = 0
  bool dynamic = false;
  Vec2 velocity;    // [m/s], dynamic only
  int source = -1;  // index in Problem::obstacles; -1 for a map cell run
};

struct ClearanceQuery {
  double distance =
      std::numeric_limits<double>::infinity();  // signed; +inf: no obstacle
  int obstacle = -1;
  DistanceResult
      witness;  // witness points and separating direction, if obstacle >= 0
};

class CollisionScene {
 public:
  // The problem's obstacles and its map (a grid or a map_server YAML). Occupied
  // cells are merged into horizontal runs, one box each. `unknown_is_occupied`
  // decides about -1 cells.
  static StatusOr<std::shared_ptr<const CollisionScene>> Build(
      const Problem& problem);
  // Build() when the problem has obstacles or a map; null otherwise.
  static StatusOr<std::shared_ptr<const CollisionScene>> BuildIfAny(
      const Problem& problem);
  ~CollisionScene();

  int size() const { return static_cast<int>(obstacles_.size()); }
  bool empty() const { return obstacles_.empty(); }
  const SceneObstacle& obstacle(int i) const { return obstacles_[i]; }
  int num_map_boxes() const { return num_map_boxes_; }

  // Obstacle i at time t (moving obstacles translated by velocity * t).
  ConvexShape ShapeAt(int i, double t) const;
  // The same without a copy for static obstacles: returns obstacle(i).shape, or
  // fills and returns *scratch for a moving one.
  const ConvexShape& ShapeAt(int i, double t, ConvexShape* scratch) const;

  // Every obstacle that can be within `radius` of (x, y) at time t (a superset,
  // from the broad phase and the moving obstacles' bounds), in increasing index
  // order.
  void Query(double x, double y, double radius, double t,
             std::vector<int>* out) const;

  // Exact minimum signed distance from the footprint at `pose` to all obstacles
  // at time t.
  ClearanceQuery Clearance(const Footprint& footprint, const Pose2& pose,
                           double t, bool with_witness = false) const;

 private:
  CollisionScene();
  // Indexes the static obstacles in the broad phase, lists the dynamic ones.
  void BuildBroadPhase();
  struct Fcl;
  std::vector<SceneObstacle> obstacles_;
  std::vector<int> dynamic_;
  std::unique_ptr<Fcl> fcl_;
  int num_map_boxes_ = 0;
  double extent_ =
      0.0;  // half-diagonal of the static obstacles' bounding box, plus margin
  Vec2 centre_;
};

}  // namespace tebvs

#endif  // TEBVS_COLLISION_SCENE_H_
