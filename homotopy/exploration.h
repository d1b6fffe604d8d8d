// Candidate paths in distinct homotopy classes, after teb_local_planner's
// graph_search.cpp: a graph from the start to the goal through keypoints left
// and right of each obstacle ahead (simple_exploration) or through samples of
// a rectangle around the start-goal line (the roadmap), edges only forward
// (normalized dot product with the start-goal direction above
// obstacle_heading_threshold) and clear of the static obstacles; a
// depth-first search lists its start-goal paths and keeps each one whose
// signature is new until max_number_classes classes are known.
#ifndef TEBVS_HOMOTOPY_EXPLORATION_H_
#define TEBVS_HOMOTOPY_EXPLORATION_H_

#include <cstdint>
#include <vector>

#include "core/options.h"
#include "core/se2.h"
#include "homotopy/signature.h"

namespace tebvs {

class CollisionScene;

struct ExplorationInput {
  Pose2 start;
  Pose2 goal;
  const std::vector<ClassObstacle>* obstacles = nullptr;  // representatives
  // Edges are checked against its static obstacles and the moving ones at
  // t = 0 (null: no check).
  const CollisionScene* scene = nullptr;
  double min_obstacle_dist = 0.5;
  double speed = 0.4;  // for the space-time signature of a path
  const HomotopyOptions* options = nullptr;
  uint64_t seed = 0;  // roadmap samples
  // Signatures already planned (found paths must differ from them all).
  std::vector<HomotopySignature> known;
  // How many new classes to find; -1: max_number_classes - known.size().
  int wanted = -1;
  // Up to extra_wanted of the paths found may be in extra_class though it is
  // known (max_number_plans_in_current_class: more bands in the class of the
  // band driven); they count towards `wanted`.
  HomotopySignature extra_class;
  int extra_wanted = 0;
  // The depth-first search stops after examining this many start-goal paths.
  int max_paths = 20000;
};

struct CandidatePath {
  std::vector<Vec2> points;  // start, ..., goal
  HomotopySignature signature;
};

struct ExplorationGraph {
  std::vector<Vec2> vertices;           // 0: start, last: goal
  std::vector<std::vector<int>> edges;  // forward, collision-free
};

// The keypoint graph (simple_exploration) or the roadmap.
ExplorationGraph BuildExplorationGraph(const ExplorationInput& in);

// New classes found by a depth-first search of `graph`, in the order found:
// at most max_number_classes - known.size().
std::vector<CandidatePath> SearchClasses(const ExplorationGraph& graph,
                                         const ExplorationInput& in);

// Whether the segment a-b keeps `margin` from every obstacle of `scene` at
// t = 0.
bool SegmentClear(const CollisionScene& scene, const Vec2& a, const Vec2& b,
                  double margin);

}  // namespace tebvs

#endif  // TEBVS_HOMOTOPY_EXPLORATION_H_
