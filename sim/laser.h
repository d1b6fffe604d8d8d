// A simulated 2D laser scanner (docs/simulation.md, "Perception"): beams
// spread evenly over laser_fov, centred on the robot's heading, cast from the
// robot's centre against every obstacle of a collision scene (points, circles,
// segments, convex polygons, each with its radius, at their position at the
// scan's time) and the occupied cells of its map (collision/scene.h builds
// them as boxes). A range is the exact distance to the first surface hit plus
// N(0, laser_range_std); beams hitting nothing within laser_range_max, or
// whose noisy range is below laser_range_min, have no return (+inf). A point
// obstacle has no extent, so a beam would never hit it: the laser sees it as
// a circle of radius kLaserPointRadius.
#ifndef TEBVS_SIM_LASER_H_
#define TEBVS_SIM_LASER_H_

#include <limits>
#include <random>
#include <vector>

#include "tebvs/core/geometry.h"
#include "tebvs/core/options.h"
#include "tebvs/core/se2.h"

namespace tebvs {

class CollisionScene;

inline constexpr double kLaserPointRadius = 0.01;  // [m]

struct LaserScan {
  Pose2 origin;            // the laser's pose (map frame) when it scanned
  double angle_min = 0.0;  // of beam 0, relative to origin.theta() [rad]
  double angle_increment = 0.0;
  std::vector<double> ranges;  // +inf: no return
  double range_max = 0.0;

  double Angle(int i) const { return angle_min + i * angle_increment; }
};

// The distance along the ray o + t d (|d| = 1, t >= 0) to the first point of
// `shape` (a convex polygon swept by its radius); 0 when o is inside it, +inf
// when the ray misses it.
double RayCast(const Vec2& o, const Vec2& d, const ConvexShape& shape);

// Beam i at angle_min + i angle_increment, angle_min = -fov / 2, increment fov
// / (beams - 1) (fov / beams for a full circle, so that no beam repeats; 0 for
// one beam). `scene` may be null (nothing to see). `rng` is the simulation's.
LaserScan Scan(const SimulationOptions& sim, const CollisionScene* scene,
               const Pose2& pose, double t, std::mt19937_64* rng);

}  // namespace tebvs

#endif  // TEBVS_SIM_LASER_H_
