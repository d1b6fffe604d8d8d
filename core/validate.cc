// ValidateProblem: one set of checks for problems from files and from code.
#include "core/validate.h"

#include <cmath>

#include "core/geometry.h"

namespace tebvs {
namespace {

using L = ProblemLimits;

std::string Num(double v) { return FormatNumber(v); }

Status Coordinate(double v, const std::string& path) {
  if (!std::isfinite(v))
    return InvalidArgumentError(path + ": must be finite, got " + Num(v));
  if (std::abs(v) > L::kMaxCoordinate)
    return InvalidArgumentError(path + ": must be within +-" +
                                Num(L::kMaxCoordinate) + " m, got " + Num(v));
  return Status::Ok();
}

Status Point(const Vec2& p, const std::string& path) {
  if (Status s = Coordinate(p.x, path + "/0"); !s.ok()) return s;
  return Coordinate(p.y, path + "/1");
}

Status Speed(double v, const std::string& path) {
  if (!std::isfinite(v) || std::abs(v) > L::kMaxSpeed)
    return InvalidArgumentError(path + ": must be finite and within +-" +
                                Num(L::kMaxSpeed) + " m/s, got " + Num(v));
  return Status::Ok();
}

Status Pose(const Pose2& p, const std::string& path) {
  if (Status s = Coordinate(p.x(), path + "/x"); !s.ok()) return s;
  if (Status s = Coordinate(p.y(), path + "/y"); !s.ok()) return s;
  // Beyond about 1e15 rad NormalizeAngle cannot recover a heading.
  if (!std::isfinite(p.theta()) || std::abs(p.theta()) > 1e6)
    return InvalidArgumentError(path +
                                "/theta: must be finite and within "
                                "+-1e6 rad, got " +
                                Num(p.theta()));
  return Status::Ok();
}

Status Count(size_t n, size_t max, const std::string& path, const char* what) {
  if (n <= max) return Status::Ok();
  return InvalidArgumentError(path + ": at most " + std::to_string(max) + " " +
                              what + " (docs/formats.md, Limits), got " +
                              std::to_string(n));
}

Status ValidateObstacle(const Obstacle& o, const std::string& path,
                        size_t* vertices) {
  switch (o.type) {
    case Obstacle::Type::kPoint:
      if (Status s = Point(o.position, path + "/position"); !s.ok()) return s;
      break;
    case Obstacle::Type::kCircle:
      if (Status s = Point(o.position, path + "/center"); !s.ok()) return s;
      if (!(o.radius > 0) || !(o.radius <= L::kMaxCoordinate))
        return InvalidArgumentError(
            path + "/radius: must be > 0 and <= " + Num(L::kMaxCoordinate) +
            ", got " + Num(o.radius));
      break;
    case Obstacle::Type::kSegment:
      if (Status s = Point(o.start, path + "/start"); !s.ok()) return s;
      if (Status s = Point(o.end, path + "/end"); !s.ok()) return s;
      if (o.start == o.end)
        return InvalidArgumentError(path + "/end: must differ from start");
      break;
    case Obstacle::Type::kPolygon: {
      const std::string vp = path + "/vertices";
      if (Status s = Count(o.vertices.size(), L::kMaxPolygonVertices, vp,
                           "vertices per polygon");
          !s.ok())
        return s;
      for (size_t k = 0; k < o.vertices.size(); ++k) {
        if (Status s = Point(o.vertices[k], vp + "/" + std::to_string(k));
            !s.ok())
          return s;
      }
      ConvexShape shape;
      if (Status s = MakeConvexPolygon(o.vertices, vp, &shape); !s.ok())
        return s;
      *vertices += o.vertices.size();
      break;
    }
  }
  if (o.dynamic) {
    if (Status s = Speed(o.velocity.x, path + "/velocity/0"); !s.ok()) return s;
    if (Status s = Speed(o.velocity.y, path + "/velocity/1"); !s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace

Status ValidatePath(const std::vector<Vec2>& path, const std::string& where,
                    size_t max_points) {
  if (Status s = Count(path.size(), max_points, where, "points"); !s.ok())
    return s;
  for (size_t i = 0; i < path.size(); ++i) {
    if (Status s = Point(path[i], where + "/" + std::to_string(i)); !s.ok())
      return s;
  }
  return Status::Ok();
}

Status ValidateMapGrid(const MapSpec& m, const std::string& path) {
  if (!(m.resolution >= L::kMinMapResolution &&
        m.resolution <= L::kMaxMapResolution))
    return InvalidArgumentError(
        path + "/resolution: must be in [" + Num(L::kMinMapResolution) + ", " +
        Num(L::kMaxMapResolution) + "] m, got " + Num(m.resolution));
  if (Status s = Point(m.origin, path + "/origin"); !s.ok()) return s;
  if (m.width <= 0 || m.height <= 0)
    return InvalidArgumentError(path +
                                "/width: width and height must be > 0, "
                                "got " +
                                std::to_string(m.width) + " x " +
                                std::to_string(m.height));
  const double cells = static_cast<double>(m.width) * m.height;
  if (cells > static_cast<double>(L::kMaxMapCells))
    return InvalidArgumentError(
        path + "/width: at most " + std::to_string(L::kMaxMapCells) +
        " cells (docs/formats.md, Limits), got " + std::to_string(m.width) +
        " x " + std::to_string(m.height));
  for (double far : {m.origin.x + m.width * m.resolution,
                     m.origin.y + m.height * m.resolution}) {
    if (!(std::abs(far) <= L::kMaxCoordinate))
      return InvalidArgumentError(path +
                                  "/resolution: the map must end within "
                                  "+-" +
                                  Num(L::kMaxCoordinate) + " m, it reaches " +
                                  Num(far));
  }
  if (m.data.size() != static_cast<size_t>(cells))
    return InvalidArgumentError(
        path + "/data: expected width * height = " + Num(cells) +
        " cells, got " + std::to_string(m.data.size()));
  for (size_t i = 0; i < m.data.size(); ++i) {
    if (m.data[i] < -1 || m.data[i] > 100)
      return InvalidArgumentError(
          path + "/data/" + std::to_string(i) +
          ": expected an integer -1 (unknown) or 0..100, got " +
          std::to_string(m.data[i]));
  }
  return Status::Ok();
}

Status ValidateProblem(const Problem& p) {
  if (Status s = ValidateConfig(p.config); !s.ok()) return s;
  if (Status s = Pose(p.start.pose, "/start"); !s.ok()) return s;
  if (Status s = Pose(p.goal.pose, "/goal"); !s.ok()) return s;
  if (Status s = Speed(p.start.v, "/start/v"); !s.ok()) return s;
  if (Status s = Speed(p.start.vy, "/start/vy"); !s.ok()) return s;
  if (Status s = Speed(p.goal.v, "/goal/v"); !s.ok()) return s;
  if (!std::isfinite(p.start.omega) || std::abs(p.start.omega) > 1e3)
    return InvalidArgumentError(
        "/start/omega: must be finite and within +-1000 rad/s, got " +
        Num(p.start.omega));
  if (p.initial_path.size() == 1)
    return InvalidArgumentError(
        "/initial_path: expected at least 2 points, got 1");
  if (Status s = ValidatePath(p.initial_path, "/initial_path"); !s.ok())
    return s;
  if (Status s = ValidatePath(p.via_points, "/via_points", L::kMaxViaPoints);
      !s.ok())
    return s;
  if (Status s = Count(p.obstacles.size(), L::kMaxObstacles, "/obstacles",
                       "obstacles");
      !s.ok())
    return s;
  size_t vertices = 0;
  for (size_t i = 0; i < p.obstacles.size(); ++i) {
    if (Status s = ValidateObstacle(
            p.obstacles[i], "/obstacles/" + std::to_string(i), &vertices);
        !s.ok())
      return s;
  }
  if (Status s = Count(vertices, L::kMaxTotalVertices, "/obstacles",
                       "polygon vertices in all");
      !s.ok())
    return s;
  if (p.map && p.map->yaml_path.empty()) return ValidateMapGrid(*p.map, "/map");
  return Status::Ok();
}

}  // namespace tebvs
