// What the planners see with perception on (docs/simulation.md,
// "Perception"): the laser (sim/laser.h) scans the true world from the true
// pose at laser_rate, the scans go into the rolling costmap
// (sim/costmap.h) at the robot's pose in the costmap's frame, and the lethal
// cells become the planners' obstacles, brought into the planner's frame:
// - TEB and TEB-VS: every lethal cell as a point obstacle (teb_local_planner's
//   include_costmap_obstacles), those further than
//   costmap_obstacles_behind_robot_dist behind the robot dropped; or, with
//   extract_obstacles, the shapes of ExtractObstacles() (costmap_converter's
//   way: clusters, then lines and convex hulls).
//   With track_obstacles, tracked moving obstacles (sim/tracker.h) replace
//   their cells as moving circles with their estimated velocity.
// - DWA: every lethal cell as its square, scored with the footprint's exact
//   clearance as with the exact obstacles.
#ifndef TEBVS_SIM_PERCEPTION_H_
#define TEBVS_SIM_PERCEPTION_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "tebvs/core/problem.h"
#include "tebvs/core/se2.h"
#include "tebvs/sim/costmap.h"
#include "tebvs/sim/laser.h"
#include "tebvs/sim/tracker.h"

namespace tebvs {

class CollisionScene;

// costmap_converter-style extraction from cell centres `cells` (a grid of
// spacing `resolution`): 8-connected clusters, each split in two along its
// longer side while its bounding box is longer than `max_extent`; then a
// single cell is a point, a cluster whose cells lie within half a cell of
// their principal axis a segment between its extreme projections, any other
// the convex hull of its cell centres. Every cell centre is within half a
// cell of a shape.
std::vector<Obstacle> ExtractObstacles(const std::vector<Vec2>& cells,
                                       double resolution, double max_extent);

class Perception {
 public:
  // `truth`: the world the laser sees (may be null); `world`: the scenario's
  // problem (its map is the static layer).
  Perception(const Problem& world, std::shared_ptr<const CollisionScene> truth,
             uint64_t seed);

  // The cycle at time t: scans if one is due (from `true_pose`), then
  // updates the costmap around `costmap_pose` (the robot in the costmap's
  // frame), its static layer placed by `map_from_costmap`.
  void Sense(double t, const Pose2& true_pose, const Pose2& costmap_pose,
             const Pose2& map_from_costmap);

  // The obstacles for a planner (kinds above) in its frame.
  // With track_obstacles, moving tracks (sim/tracker.h) become moving
  // circles at their position at time t with their velocity, and the cells
  // within their radius plus two cells are dropped.
  std::vector<Obstacle> ForTeb(const Pose2& planner_from_costmap,
                               const Pose2& robot_in_planner, double t) const;
  std::vector<Obstacle> ForDwa(const Pose2& planner_from_costmap) const;

  const RollingCostmap& costmap() const { return costmap_; }
  const std::optional<LaserScan>& last_scan() const { return scan_; }
  const ObstacleTracker& tracker() const { return tracker_; }

 private:
  SimulationOptions sim_;
  std::shared_ptr<const CollisionScene> truth_;
  RollingCostmap costmap_;
  std::mt19937_64 rng_;
  std::optional<LaserScan> scan_;
  ObstacleTracker tracker_;
  double next_scan_ = 0.0;
};

}  // namespace tebvs

#endif  // TEBVS_SIM_PERCEPTION_H_
