// Which obstacles constrain which pose (teb_local_planner's default
// association; with legacy_obstacle_association its legacy one for the static
// obstacles, each on its nearest pose and obstacle_poses_affected neighbours):
// obstacles within obstacle_association_force_inclusion_factor *
// min_obstacle_dist of the footprint always; beyond
// obstacle_association_cutoff_factor * min_obstacle_dist never; otherwise the
// nearest on the left and the nearest on the right of the pose's heading.
// Candidates come from the scene's broad phase; distances are exact. Moving
// obstacles are taken at the pose's time.
#ifndef TEBVS_COLLISION_ASSOCIATION_H_
#define TEBVS_COLLISION_ASSOCIATION_H_

#include <vector>

#include "tebvs/collision/scene.h"
#include "tebvs/core/band.h"
#include "tebvs/core/footprint.h"
#include "tebvs/core/options.h"

namespace tebvs {

// The obstacles associated with one pose at time `t` (sorted indices).
std::vector<int> AssociatePose(const CollisionScene& scene,
                               const Footprint& footprint, const Pose2& pose,
                               double t, const ObstacleOptions& options);

// Per pose, the associated obstacle indices (empty for start and goal, which
// are fixed): AssociatePose of each other pose at its time stamp.
std::vector<std::vector<int>> AssociateObstacles(
    const CollisionScene& scene, const Footprint& footprint, const Band& band,
    const ObstacleOptions& options);

// The smallest clearance over the band's poses and samples between them (at
// most `step` m and `angle_step` rad apart), and whether the first
// `check_poses` poses (with the samples between them) are collision-free, as
// teb_local_planner's feasibility check. That region is sampled whole, up to
// kMaxRegionSegmentSamples per segment (`region_complete` false beyond: a
// segment over 5 km); the rest of the band at most kMaxSegmentSamples per
// segment (coarser beyond 50 m) and, with `max_seconds` > 0, until that much
// time has passed (`complete` false when either cut samples). The poses
// themselves are always checked.
struct BandClearance {
  double min_clearance = std::numeric_limits<double>::infinity();
  // The same over the poses only (where the obstacle terms act).
  double min_clearance_at_poses = std::numeric_limits<double>::infinity();
  bool collides = false;  // anywhere along the band
  bool first_poses_collide = false;
  bool complete = true;         // beyond the region: every sample checked
  bool region_complete = true;  // the first check_poses poses: every sample
};
inline constexpr double kMaxSegmentSamples = 1000;
inline constexpr double kMaxRegionSegmentSamples = 100000;
BandClearance CheckBand(const CollisionScene& scene, const Footprint& footprint,
                        const Band& band, int check_poses, double step = 0.05,
                        double angle_step = 0.1, double max_seconds = 0.0);

}  // namespace tebvs

#endif  // TEBVS_COLLISION_ASSOCIATION_H_
