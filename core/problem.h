// A planning problem as read from a problem file
// (docs/formats.md): start state, goal, optional initial path
// and via-points, obstacles and map as plain geometry, the method and the
// options.
#ifndef TEBVS_CORE_PROBLEM_H_
#define TEBVS_CORE_PROBLEM_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tebvs/core/options.h"
#include "tebvs/core/se2.h"

namespace tebvs {

struct StartState {
  Pose2 pose;
  double v = 0.0;      // measured linear velocity [m/s]
  double vy = 0.0;     // measured lateral velocity [m/s] (omni)
  double omega = 0.0;  // measured angular velocity [rad/s]
};

struct GoalState {
  Pose2 pose;
  double v = 0.0;  // velocity wanted at the goal [m/s]
};

struct Obstacle {
  enum class Type { kPoint, kCircle, kSegment, kPolygon };
  Type type = Type::kPoint;
  Vec2 position;  // point; circle centre
  double radius = 0.0;
  Vec2 start, end;             // segment
  std::vector<Vec2> vertices;  // polygon, world frame
  bool dynamic = false;        // moves with constant `velocity`
  Vec2 velocity;               // [m/s]
};

// An occupancy grid, row-major from `origin` (lower-left corner of cell 0),
// values 0 free, 100 occupied, -1 unknown (nav_msgs/OccupancyGrid). Or a ROS
// map_server YAML to load.
struct MapSpec {
  double resolution = 0.0;
  Vec2 origin;
  int width = 0;
  int height = 0;
  std::vector<int8_t> data;
  std::string
      yaml_path;  // set instead of the grid: resolved against the problem file
};

inline bool operator==(const Vec2& a, const Vec2& b) {
  return a.x == b.x && a.y == b.y;
}
inline bool operator==(const Obstacle& a, const Obstacle& b) {
  return a.type == b.type && a.position == b.position && a.radius == b.radius &&
         a.start == b.start && a.end == b.end && a.vertices == b.vertices &&
         a.dynamic == b.dynamic && a.velocity == b.velocity;
}
inline bool operator==(const MapSpec& a, const MapSpec& b) {
  return a.resolution == b.resolution && a.origin == b.origin &&
         a.width == b.width && a.height == b.height && a.data == b.data &&
         a.yaml_path == b.yaml_path;
}

struct Problem {
  StartState start;
  GoalState goal;
  std::vector<Vec2> initial_path;
  std::vector<Vec2> via_points;
  std::vector<Obstacle> obstacles;
  std::optional<MapSpec> map;
  Method method = Method::kTeb;
  PlannerConfig config;
  // The planner keeps its collision scene while the obstacles and the map stay
  // the same. 0 (default): it compares them with the last plan's, field by
  // field and cell by cell. Nonzero: a version the caller stamps on them; the
  // same value as the last plan's means unchanged (no comparison), a new value
  // rebuilds the scene. Not part of the problem file.
  uint64_t scene_version = 0;
};

}  // namespace tebvs

#endif  // TEBVS_CORE_PROBLEM_H_
