// A rolling local costmap as costmap_2d's local costmap with an obstacle
// layer, a static layer and an inflation layer (docs/simulation.md,
// "Perception"). A square window of costmap_size metres in cells of
// costmap_resolution, kept centred on the robot in the costmap's frame (the
// odometry frame, or the map frame without the odometry model): its origin
// snaps to whole cells, and cells that stay inside keep their state when it
// moves. Each laser scan first clears, for every beam, the cells its ray
// crosses from the laser up to min(range, raytrace_range) (the end cell
// excluded, Bresenham as costmap_2d's raytraceLine; a beam without a return
// clears raytrace_range), then marks the cell of every return closer than
// obstacle_range as lethal: marks win over clearing, as in costmap_2d. The
// static layer (the scenario's map, costmap_static_map) makes the cells whose
// centre lies in an occupied map cell lethal; scans never clear it. Cells
// start free (costmap_2d's local costmap: track_unknown_space false).
#ifndef TEBVS_SIM_COSTMAP_H_
#define TEBVS_SIM_COSTMAP_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "tebvs/collision/occupancy_map.h"
#include "tebvs/core/options.h"
#include "tebvs/core/se2.h"
#include "tebvs/sim/laser.h"

namespace tebvs {

class RollingCostmap {
 public:
  // costmap_2d's cost values.
  static constexpr uint8_t kFree = 0;
  static constexpr uint8_t kInscribed = 253;
  static constexpr uint8_t kLethal = 254;

  // `static_map`: the scenario's map (map frame), or none.
  RollingCostmap(const SimulationOptions& sim,
                 std::optional<OccupancyGrid> static_map,
                 bool unknown_is_occupied);

  // Moves the window so that it is centred on `robot` (costmap frame).
  void UpdateOrigin(const Vec2& robot);
  // Clears along each beam of `scan`, then marks its returns; `laser` is the
  // laser's pose in the costmap frame when it scanned.
  void AddScan(const LaserScan& scan, const Pose2& laser);
  // Refreshes the static layer with the map placed by `map_from_costmap`.
  void UpdateStatic(const Pose2& map_from_costmap);

  int size() const { return n_; }  // cells per side
  double resolution() const { return res_; }
  // The lower-left corner of cell (0, 0) in the costmap frame.
  Vec2 origin() const { return Vec2{ox_ * res_, oy_ * res_}; }
  Vec2 CellCentre(int i, int j) const {
    return Vec2{(ox_ + i + 0.5) * res_, (oy_ + j + 0.5) * res_};
  }
  // Cell (i, j) of the window containing p; false outside.
  bool CellOf(const Vec2& p, int* i, int* j) const;
  bool Lethal(int i, int j) const {
    return marks_[Index(i, j)] != 0 || static_[Index(i, j)] != 0;
  }
  bool Marked(int i, int j) const { return marks_[Index(i, j)] != 0; }
  // The centres of the lethal cells, row by row.
  std::vector<Vec2> LethalCells() const;
  // The inflation layer for a robot of `inscribed_radius`: kLethal on lethal
  // cells, kInscribed within inscribed_radius of one, 252 exp(-f (d -
  // inscribed_radius)) within costmap_inflation (f: the dwa section's
  // cost_scaling_factor, passed in), 0 beyond; d between cell centres.
  std::vector<uint8_t> Costs(double inscribed_radius,
                             double cost_scaling_factor) const;

 private:
  int Index(int i, int j) const { return j * n_ + i; }
  // Calls f(i, j) on the window cells of the Bresenham line from cell (x0, y0)
  // towards (x1, y1), in the window's global cell coordinates, the end
  // excluded.
  template <typename F>
  void Raytrace(int64_t x0, int64_t y0, int64_t x1, int64_t y1, F f) const;

  SimulationOptions sim_;
  std::optional<OccupancyGrid> map_;
  bool unknown_is_occupied_;
  double res_;
  int n_;
  int64_t ox_ = 0, oy_ = 0;      // the window's lower-left cell, global indices
  std::vector<uint8_t> marks_;   // obstacle layer
  std::vector<uint8_t> static_;  // static layer
};

}  // namespace tebvs

#endif  // TEBVS_SIM_COSTMAP_H_
