// The checks every problem passes before it is planned, whether it was read
// from a file or built in code, and the documented limits of what tebvs plans
// (docs/formats.md, "Limits"). The limits keep a plan's work bounded: within
// them the whole plan, feasibility check included, fits max_solve_time
// (docs/design.md, "Time budget").
#ifndef TEBVS_CORE_VALIDATE_H_
#define TEBVS_CORE_VALIDATE_H_

#include <cstddef>
#include <string>
#include <vector>

#include "tebvs/core/problem.h"
#include "tebvs/core/status.h"

namespace tebvs {

struct ProblemLimits {
  static constexpr double kMaxCoordinate = 1e6;  // |x|, |y| of everything [m]
  static constexpr double kMaxSpeed = 100.0;     // measured and obstacle [m/s]
  static constexpr double kMaxFootprintExtent = 100.0;  // from the origin [m]
  static constexpr size_t kMaxFootprintVertices = 100;
  static constexpr size_t kMaxObstacles = 10000;
  static constexpr size_t kMaxPolygonVertices = 1000;  // one obstacle
  static constexpr size_t kMaxTotalVertices = 100000;  // all obstacles
  static constexpr size_t kMaxPathPoints = 10000;      // initial / global path
  static constexpr size_t kMaxViaPoints = 1000;
  static constexpr size_t kMaxMapCells = size_t{1} << 24;  // 4096 x 4096
  static constexpr double kMinMapResolution = 1e-4;        // [m]
  static constexpr double kMaxMapResolution = 100.0;       // [m]
};

// The configuration (ValidateConfig), the start and goal, the paths, every
// obstacle and the map grid, each against its rules and the limits above.
// Messages name the JSON path a problem file would have:
// "/obstacles/3/center/0: must be finite, got nan".
Status ValidateProblem(const Problem& problem);

// A map grid (MapSpec without yaml_path, or one loaded from a map_server
// file): resolution, origin and extent within the limits, at most
// kMaxMapCells cells, data of width x height values in -1..100. `path` names
// it in messages ("/map" or the YAML file).
Status ValidateMapGrid(const MapSpec& map, const std::string& path);

// A path of points (initial_path, a scenario's global_path): at most
// kMaxPathPoints, each finite and within kMaxCoordinate.
Status ValidatePath(const std::vector<Vec2>& path, const std::string& where,
                    size_t max_points = ProblemLimits::kMaxPathPoints);

}  // namespace tebvs

#endif  // TEBVS_CORE_VALIDATE_H_
