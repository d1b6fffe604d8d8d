// The problem reader (see core/problem_json.h). Inside this file errors are
// thrown as JsonError (core/json_fields.h) and caught at the entry points,
// where they become a Status carrying the JSON path.
#include "core/problem_json.h"

#include <optional>

#include "core/geometry.h"
#include "core/json_fields.h"
#include "core/ros_params.h"
#include "core/validate.h"

namespace tebvs {
namespace json_fields {
namespace {

// Polygons must be convex and simple (not decomposed): a clear error otherwise.
void CheckConvex(const std::vector<Vec2>& vertices, const std::string& path) {
  ConvexShape shape;
  Status s = MakeConvexPolygon(vertices, path, &shape);
  if (!s.ok()) throw JsonError{path, s.message().substr(path.size() + 2)};
}

// The "vertices" of a convex polygon: 3 to `max_count` (`max_what`).
std::vector<Vec2> ReadVertices(const json& v, const std::string& path,
                               size_t max_count, const char* max_what) {
  std::vector<Vec2> vertices =
      Points(Require(v, "vertices", path), path + "/vertices", 3, "vertices",
             max_count, max_what);
  CheckConvex(vertices, path + "/vertices");
  return vertices;
}

// An unknown "type" of `v`; `expected` lists the known ones.
[[noreturn]] void FailType(const json& v, const std::string& path,
                           const char* expected) {
  Fail(path + "/type", std::string("expected one of ") + expected + ", got " +
                           Describe(v["type"]));
}

Pose2 ReadPose(const json& obj, const std::string& path) {
  return Pose2(Number(Require(obj, "x", path), path + "/x"),
               Number(Require(obj, "y", path), path + "/y"),
               Number(Require(obj, "theta", path), path + "/theta"));
}

// The footprint's values; their rules (radii > 0, a line of two distinct
// points, the extent) are ValidateFootprint's, the same for a footprint built
// in code.
FootprintSpec ReadFootprint(const json& v, const std::string& path) {
  Object(v, path);
  FootprintSpec f;
  const std::optional<FootprintSpec::Type> type = FootprintTypeFromName(
      ChoiceName(*FindChoice("footprint_type"), Require(v, "type", path),
                 path + "/type"));
  f.type = *type;
  switch (*type) {
    case FootprintSpec::Type::kPoint:
      CheckKeys(v, path, {"type"});
      break;
    case FootprintSpec::Type::kCircle:
      CheckKeys(v, path, {"type", "radius"});
      f.radius = Number(Require(v, "radius", path), path + "/radius");
      break;
    case FootprintSpec::Type::kTwoCircles:
      CheckKeys(v, path,
                {"type", "front_offset", "front_radius", "rear_offset",
                 "rear_radius"});
      f.front_offset =
          Number(Require(v, "front_offset", path), path + "/front_offset");
      f.front_radius =
          Number(Require(v, "front_radius", path), path + "/front_radius");
      f.rear_offset =
          Number(Require(v, "rear_offset", path), path + "/rear_offset");
      f.rear_radius =
          Number(Require(v, "rear_radius", path), path + "/rear_radius");
      break;
    case FootprintSpec::Type::kLine:
      CheckKeys(v, path, {"type", "start", "end"});
      f.line_start = Point(Require(v, "start", path), path + "/start");
      f.line_end = Point(Require(v, "end", path), path + "/end");
      break;
    case FootprintSpec::Type::kPolygon:
      CheckKeys(v, path, {"type", "vertices"});
      f.vertices = ReadVertices(v, path, ProblemLimits::kMaxFootprintVertices,
                                "vertices");
      break;
  }
  return f;
}

void ReadRobot(const json& v, const std::string& path, Problem* problem) {
  ReadSection(v, "robot", path, {"kinematics", "footprint"}, &problem->config);
  ReadChoiceKey(v, "kinematics", "kinematics", problem);
  if (auto it = v.find("footprint"); it != v.end()) {
    problem->config.robot.footprint = ReadFootprint(*it, path + "/footprint");
  }
}

Obstacle ReadObstacle(const json& v, const std::string& path) {
  Object(v, path);
  Obstacle o;
  const std::string type = String(Require(v, "type", path), path + "/type");
  if (type == "point") {
    CheckKeys(v, path, {"type", "position", "velocity"});
    o.type = Obstacle::Type::kPoint;
    o.position = Point(Require(v, "position", path), path + "/position");
  } else if (type == "circle") {
    CheckKeys(v, path, {"type", "center", "radius", "velocity"});
    o.type = Obstacle::Type::kCircle;
    o.position = Point(Require(v, "center", path), path + "/center");
    // Range checked by ValidateProblem, in the words a problem built in code
    // gets.
    o.radius = Number(Require(v, "radius", path), path + "/radius");
  } else if (type == "segment") {
    CheckKeys(v, path, {"type", "start", "end", "velocity"});
    o.type = Obstacle::Type::kSegment;
    o.start = Point(Require(v, "start", path), path + "/start");
    o.end = Point(Require(v, "end", path), path + "/end");
    if (o.start.x == o.end.x && o.start.y == o.end.y)
      Fail(path + "/end", "must differ from start");
  } else if (type == "polygon") {
    CheckKeys(v, path, {"type", "vertices", "velocity"});
    o.type = Obstacle::Type::kPolygon;
    o.vertices = ReadVertices(v, path, ProblemLimits::kMaxPolygonVertices,
                              "vertices per polygon");
  } else {
    FailType(v, path, "\"point\", \"circle\", \"segment\", \"polygon\"");
  }
  if (auto it = v.find("velocity"); it != v.end()) {
    o.velocity = Point(*it, path + "/velocity");
    o.dynamic = true;
  }
  return o;
}

// "/obstacles": counted before any is read.
std::vector<Obstacle> ReadObstacles(const json& v) {
  if (!v.is_array())
    Fail("/obstacles", "expected an array of obstacles, got " + Describe(v));
  if (v.size() > ProblemLimits::kMaxObstacles)
    Fail("/obstacles", "at most " +
                           std::to_string(ProblemLimits::kMaxObstacles) +
                           " obstacles (docs/formats.md, Limits), got " +
                           std::to_string(v.size()));
  std::vector<Obstacle> out;
  for (size_t i = 0; i < v.size(); ++i)
    out.push_back(ReadObstacle(v[i], "/obstacles/" + std::to_string(i)));
  return out;
}

MapSpec ReadMap(const json& v, const std::string& path,
                const std::string& base_dir) {
  Object(v, path);
  MapSpec m;
  if (v.contains("yaml")) {
    CheckKeys(v, path, {"yaml"});
    const std::string rel = String(v["yaml"], path + "/yaml");
    if (rel.empty())
      Fail(path + "/yaml", "expected a file name, got an empty string");
    m.yaml_path =
        (rel[0] == '/' || base_dir.empty()) ? rel : base_dir + "/" + rel;
    return m;
  }
  CheckKeys(v, path,
            {"resolution", "origin", "width", "height", "data", "yaml"});
  m.resolution = Number(Require(v, "resolution", path),
                        path + "/resolution");  // ValidateMapGrid's words
  m.origin = Point(Require(v, "origin", path), path + "/origin");
  m.width = Integer(Require(v, "width", path), path + "/width");
  m.height = Integer(Require(v, "height", path), path + "/height");
  if (m.width <= 0)
    Fail(path + "/width",
         "must be an integer > 0, got " + std::to_string(m.width));
  if (m.height <= 0)
    Fail(path + "/height",
         "must be an integer > 0, got " + std::to_string(m.height));
  const json& data = Require(v, "data", path);
  if (!data.is_array())
    Fail(path + "/data",
         "expected an array of cell values, got " + Describe(data));
  const double cells = static_cast<double>(m.width) * m.height;
  if (static_cast<double>(data.size()) != cells) {
    Fail(path + "/data", "expected width * height = " + FormatNumber(cells) +
                             " cells, got " + std::to_string(data.size()));
  }
  m.data.resize(data.size());
  for (size_t i = 0; i < data.size(); ++i) {
    const json& c = data[i];
    const bool ok = c.is_number_integer() && c.get<int64_t>() >= -1 &&
                    c.get<int64_t>() <= 100;
    if (!ok) {
      Fail(path + "/data/" + std::to_string(i),
           "expected an integer -1 (unknown) or 0..100, got " + Describe(c));
    }
    m.data[i] = static_cast<int8_t>(c.get<int64_t>());
  }
  return m;
}

void ReadAdmm(const json& v, const std::string& path, Problem* problem) {
  ReadSection(v, "admm", path, {"preset", "split"}, &problem->config);
  ReadChoiceKey(v, "preset", "admm_preset", problem);
  ReadChoiceKey(v, "split", "admm_split", problem);
}

}  // namespace

Problem ReadProblem(const json& doc, const std::string& base_dir,
                    RosParamsContext* ros) {
  Object(doc, "");
  if (ros == nullptr && doc.contains("ros_params"))
    Fail("/ros_params",
         "in a scenario the teb_local_planner parameter file is given at the "
         "scenario's root");
  // defaults < the parameter file < the document's fields: the file's values
  // fill in what the document does not give.
  const json merged =
      ros == nullptr ? json() : ApplyRosParams(doc, base_dir, false, ros);
  const json& root = ros == nullptr ? doc : merged;
  CheckKeys(root, "",
            {"start", "goal", "initial_path", "via_points", "robot",
             "obstacles", "map", "method", "trajectory", "obstacle_options",
             "optimization", "admm", "homotopy", "dwa", "recovery", "solver"});
  Problem p;
  {
    const json& s = Object(Require(root, "start", ""), "/start");
    CheckKeys(s, "/start", {"x", "y", "theta", "v", "vy", "omega"});
    p.start.pose = ReadPose(s, "/start");
    p.start.v = OptionalNumber(s, "v", "/start", 0.0);
    p.start.vy = OptionalNumber(s, "vy", "/start", 0.0);
    p.start.omega = OptionalNumber(s, "omega", "/start", 0.0);
  }
  {
    const json& g = Object(Require(root, "goal", ""), "/goal");
    CheckKeys(g, "/goal", {"x", "y", "theta", "v"});
    p.goal.pose = ReadPose(g, "/goal");
    p.goal.v = OptionalNumber(g, "v", "/goal", 0.0);
  }
  ReadRobot(Require(root, "robot", ""), "/robot", &p);
  if (auto it = root.find("initial_path"); it != root.end()) {
    p.initial_path = Points(*it, "/initial_path", 2, "points");
  }
  if (auto it = root.find("via_points"); it != root.end()) {
    p.via_points =
        Points(*it, "/via_points", 0, "points", ProblemLimits::kMaxViaPoints);
  }
  if (auto it = root.find("obstacles"); it != root.end())
    p.obstacles = ReadObstacles(*it);
  if (auto it = root.find("map"); it != root.end())
    p.map = ReadMap(*it, "/map", base_dir);
  ReadChoiceKey(root, "method", "method", &p);
  if (auto it = root.find("trajectory"); it != root.end()) {
    ReadSection(*it, "trajectory", "/trajectory", {}, &p.config);
  }
  if (auto it = root.find("obstacle_options"); it != root.end()) {
    ReadSection(*it, "obstacles", "/obstacle_options", {}, &p.config);
  }
  if (auto it = root.find("optimization"); it != root.end()) {
    ReadSection(*it, "optimization", "/optimization", {"prefer_rotdir"},
                &p.config);
    ReadChoiceKey(*it, "prefer_rotdir", "prefer_rotdir", &p);
  }
  if (auto it = root.find("admm"); it != root.end()) ReadAdmm(*it, "/admm", &p);
  if (auto it = root.find("homotopy"); it != root.end()) {
    ReadSection(*it, "homotopy", "/homotopy", {}, &p.config);
  }
  if (auto it = root.find("dwa"); it != root.end()) {
    ReadSection(*it, "dwa", "/dwa", {}, &p.config);
  }
  if (auto it = root.find("recovery"); it != root.end()) {
    ReadSection(*it, "recovery", "/recovery", {}, &p.config);
  }
  if (auto it = root.find("solver"); it != root.end()) {
    ReadSection(*it, "solver", "/solver", {}, &p.config);
  }
  return p;
}

}  // namespace json_fields

namespace {

// ParseProblem with the flag's parameter file already read (or nullptr).
StatusOr<Problem> Parse(const std::string& text, const std::string& base_dir,
                        const RosParamsOptions& options,
                        const RosParamsOverlay* flag) {
  RosParamsOverlay used;
  RosParamsContext ctx{flag, options.strict, &used};
  StatusOr<Problem> problem = json_fields::ParseDocument<Problem>(
      text, "problem", [&](const json_fields::json& root) {
        return json_fields::ReadProblem(root, base_dir, &ctx);
      });
  if (problem.ok()) {
    Status s = ValidateProblem(*problem);
    if (!s.ok()) problem = s;
  }
  // A bad value that came from the parameter file says so.
  if (!problem.ok() && ctx.applied)
    return Status(problem.status().code(),
                  WithRosOrigin(problem.status().message(), used));
  if (problem.ok()) ReportRosParams(ctx, options);
  return problem;
}

}  // namespace

StatusOr<Problem> ParseProblem(const std::string& text,
                               const std::string& base_dir) {
  return ParseProblem(text, base_dir, RosParamsOptions());
}

StatusOr<Problem> ParseProblem(const std::string& text,
                               const std::string& base_dir,
                               const RosParamsOptions& ros) {
  std::optional<RosParamsOverlay> flag;
  if (Status s = LoadRosParamsFlagFile(ros, &flag); !s.ok()) return s;
  return Parse(text, base_dir, ros, flag ? &*flag : nullptr);
}

StatusOr<Problem> LoadProblemFile(const std::string& path) {
  return LoadProblemFile(path, RosParamsOptions());
}

StatusOr<Problem> LoadProblemFile(const std::string& path,
                                  const RosParamsOptions& ros) {
  std::optional<RosParamsOverlay> flag;
  if (Status s = LoadRosParamsFlagFile(ros, &flag); !s.ok()) return s;
  return json_fields::LoadFile<Problem>(
      path, [&](const std::string& text, const std::string& dir) {
        return Parse(text, dir, ros, flag ? &*flag : nullptr);
      });
}

}  // namespace tebvs
