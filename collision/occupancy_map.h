// Occupancy grids: the problem's `map.data` grid or a ROS map_server map (YAML
// + PGM image), and their occupied cells as boxes.
#ifndef TEBVS_COLLISION_OCCUPANCY_MAP_H_
#define TEBVS_COLLISION_OCCUPANCY_MAP_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tebvs/core/geometry.h"
#include "tebvs/core/problem.h"
#include "tebvs/core/status.h"

namespace tebvs {

// A problem's MapSpec grid with cell look-ups: row-major from `origin`
// (lower-left corner of cell 0; row 0 is the lowest y), values as
// nav_msgs/OccupancyGrid: 0 free, 100 occupied, -1 unknown.
struct OccupancyGrid : MapSpec {
  int8_t At(int col, int row) const {
    return data[static_cast<size_t>(row) * width + col];
  }
  // Cell containing (x, y); false outside the grid.
  bool CellOf(double x, double y, int* col, int* row) const;
};

// Loads a map_server map: `image`, `resolution`, `origin` [x, y, yaw = 0],
// `negate`, `occupied_thresh`, `free_thresh` (mode trinary). The image (binary
// or ASCII PGM) is resolved against the YAML's folder; its top row is the
// highest y. Pixel p gives occupancy (255 - p) / 255 (p / 255 with negate):
// above occupied_thresh occupied, below free_thresh free, otherwise unknown.
// Errors name the file and the key.
// `image_path`, if given, receives the image file it read.
StatusOr<OccupancyGrid> LoadRosMap(const std::string& yaml_path,
                                   std::string* image_path = nullptr);

// Reads a map_server map named by `problem->map->yaml_path` into the grid and
// clears the path, so that planning it reads no file. Loaders call this
// (tebvs's commands do); a Problem built in code may call it or leave the
// path for Planner::Plan to read.
// `read`, if given, gets the files read appended (the YAML and its image: the
// commands refuse them as outputs).
Status LoadMapFiles(Problem* problem, std::vector<std::string>* read = nullptr);

// A binary (P5) or ASCII (P2) PGM image: its size and its pixels scaled to
// 0..255, top row first. Every pixel must be a whole number 0..maxval; at
// most ProblemLimits::kMaxMapCells pixels. `name` names it in messages.
Status ParsePgm(const std::string& bytes, const std::string& name, int* width,
                int* height, std::vector<int>* pixels);

OccupancyGrid GridFromSpec(const MapSpec& spec);

// Cells with value >= 65 (map_server's default occupied threshold), and -1 if
// `unknown_is_occupied`, merged into horizontal runs: one box per run.
std::vector<ConvexShape> OccupiedBoxes(const OccupancyGrid& grid,
                                       bool unknown_is_occupied);

}  // namespace tebvs

#endif  // TEBVS_COLLISION_OCCUPANCY_MAP_H_
