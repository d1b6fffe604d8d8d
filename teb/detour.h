// The path a cold band starts along when the straight line to the goal (or a
// leg of its initial_path or via-points) is blocked: a grid A* around the
// static obstacles (the job of the global planner that feeds teb_local_planner,
// which otherwise explores homotopy classes). Without it a band initialized
// through an obstacle stays stuck in front of it: per-pose clearance terms push
// the poses along the line, not around (docs/design.md, "Detour search").
#ifndef TEBVS_TEB_DETOUR_H_
#define TEBVS_TEB_DETOUR_H_

#include <cstdint>
#include <vector>

#include "core/footprint.h"
#include "core/se2.h"

namespace tebvs {

class CollisionScene;

struct DetourOptions {
  double resolution = 0.05;  // grid cell [m]
  double margin = 2.0;       // the window: the line's bounding box plus this
  // A point closer than `blocked` to a static obstacle cannot be on the path
  // (the footprint's inscribed radius); closer than `wanted` costs extra (its
  // bounding radius plus min_obstacle_dist).
  double blocked = 0.0;
  double wanted = 0.0;
  // The resolution is coarsened to keep the grid within max_cells cells and
  // its rasterization within max_work cell updates (a few milliseconds).
  int max_cells = 250000;
  double max_work = 1e6;
};

// Radius of the largest origin-centred disc inside the footprint (0 for a
// point or a line).
double InscribedRadius(const Footprint& footprint);

struct DetourResult {
  bool blocked = false;    // the straight line comes closer than `blocked`
  std::vector<Vec2> path;  // start ... goal; empty when not blocked or no path
  int64_t cells_evaluated = 0;  // rasterized cell updates
};

// Is the straight line from `start` to `goal` blocked by a static obstacle of
// `scene` (closer than `blocked`), and if so the shortest path around within
// the window: A* over the 8-connected grid, cells closer than `blocked` (at
// least one cell) impassable, a step costing its length times
// 1 + (wanted - d) / (wanted - blocked) below `wanted`; then shortened by line
// of sight (a shortcut, checked exactly, stays as clear as the grid path it
// replaces up to half a cell, and never closer than `blocked`). If the window
// holds no path, a window three times as wide is tried. No path when the start
// or the goal itself is blocked or neither window holds one. The work is
// bounded by max_cells and max_work, not by a time budget.
DetourResult SearchDetour(const CollisionScene& scene, const Vec2& start,
                          const Vec2& goal, const DetourOptions& options);

// `path` (start ... goal: an initial_path or the via-points) with every leg
// that a static obstacle blocks replaced by SearchDetour's path around it
// (kept as it is where SearchDetour finds none).
std::vector<Vec2> RouteAround(const CollisionScene& scene,
                              const std::vector<Vec2>& path,
                              const DetourOptions& options);

}  // namespace tebvs

#endif  // TEBVS_TEB_DETOUR_H_
