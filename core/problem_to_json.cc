// Writing a Problem in the problem-file format (core/problem_json.h).
#include <nlohmann/json.hpp>

#include "core/parameters.h"
#include "core/problem_json.h"

namespace tebvs {
namespace {

using ojson = nlohmann::ordered_json;

ojson Xy(const Vec2& v) { return ojson::array({v.x, v.y}); }

ojson Points(const std::vector<Vec2>& points) {
  ojson out = ojson::array();
  for (const Vec2& p : points) out.push_back(Xy(p));
  return out;
}

ojson FootprintJson(const FootprintSpec& f) {
  ojson j = {{"type", FootprintTypeName(f.type)}};
  switch (f.type) {
    case FootprintSpec::Type::kPoint:
      break;
    case FootprintSpec::Type::kCircle:
      j["radius"] = f.radius;
      break;
    case FootprintSpec::Type::kTwoCircles:
      j["front_offset"] = f.front_offset;
      j["front_radius"] = f.front_radius;
      j["rear_offset"] = f.rear_offset;
      j["rear_radius"] = f.rear_radius;
      break;
    case FootprintSpec::Type::kLine:
      j["start"] = Xy(f.line_start);
      j["end"] = Xy(f.line_end);
      break;
    case FootprintSpec::Type::kPolygon:
      j["vertices"] = Points(f.vertices);
      break;
  }
  return j;
}

ojson ObstacleJson(const Obstacle& o) {
  ojson j;
  switch (o.type) {
    case Obstacle::Type::kPoint:
      j = {{"type", "point"}, {"position", Xy(o.position)}};
      break;
    case Obstacle::Type::kCircle:
      j = {
          {"type", "circle"}, {"center", Xy(o.position)}, {"radius", o.radius}};
      break;
    case Obstacle::Type::kSegment:
      j = {{"type", "segment"}, {"start", Xy(o.start)}, {"end", Xy(o.end)}};
      break;
    case Obstacle::Type::kPolygon:
      j = {{"type", "polygon"}, {"vertices", Points(o.vertices)}};
      break;
  }
  if (o.dynamic) j["velocity"] = Xy(o.velocity);
  return j;
}

ojson MapJson(const MapSpec& m) {
  if (!m.yaml_path.empty()) return {{"yaml", m.yaml_path}};
  ojson data = ojson::array();
  for (int8_t c : m.data) data.push_back(static_cast<int>(c));
  return {{"resolution", m.resolution},
          {"origin", Xy(m.origin)},
          {"width", m.width},
          {"height", m.height},
          {"data", std::move(data)}};
}

// Every registered option of the problem's sections, under its JSON key.
void WriteOptions(const PlannerConfig& c, ojson* root) {
  for (const ParamInfo& p : Parameters()) {
    const std::string section = p.section;
    if (section == "simulation" || section == "noise" ||
        section == "perception")
      continue;  // scenarios
    const std::string key =
        section == "obstacles" ? "obstacle_options" : section;
    ojson& s = (*root)[key];
    switch (p.type) {
      case ParamType::kBool:
        s[p.name] = p.Get(c) != 0.0;
        break;
      case ParamType::kInt:
        s[p.name] = static_cast<int>(p.Get(c));
        break;
      case ParamType::kDouble:
        s[p.name] = p.Get(c);
        break;
    }
  }
}

// The name option `name` (core/parameters.h) at its JSON path; a value that
// is empty (no admm.preset, no admm.split) is left out.
void WriteChoice(const char* name, const Problem& p, ojson* root) {
  const ChoiceInfo& c = *FindChoice(name);
  const std::vector<std::string> value = c.get(p);
  if (value.empty()) return;
  const std::string path = c.path;
  ojson* at = root;
  size_t from = 1;  // after the leading "/"
  for (size_t slash = path.find('/', from); slash != std::string::npos;
       slash = path.find('/', from)) {
    at = &(*at)[path.substr(from, slash - from)];
    from = slash + 1;
  }
  (*at)[path.substr(from)] =
      c.kind == ChoiceKind::kList ? ojson(value) : ojson(value[0]);
}

}  // namespace

std::string ProblemToJson(const Problem& p, int indent) {
  ojson j;
  j["start"] = {{"x", p.start.pose.x()},
                {"y", p.start.pose.y()},
                {"theta", p.start.pose.theta()},
                {"v", p.start.v},
                {"vy", p.start.vy},
                {"omega", p.start.omega}};
  j["goal"] = {{"x", p.goal.pose.x()},
               {"y", p.goal.pose.y()},
               {"theta", p.goal.pose.theta()},
               {"v", p.goal.v}};
  WriteChoice("method", p, &j);
  WriteChoice("kinematics", p, &j);
  // The footprint's type is written with its geometry.
  j["robot"]["footprint"] = FootprintJson(p.config.robot.footprint);
  WriteOptions(p.config, &j);
  // Written only when a direction is preferred: dumps of problems without one
  // stay as they were.
  if (p.config.optimization.prefer_rotdir != RotDir::kNone)
    WriteChoice("prefer_rotdir", p, &j);
  WriteChoice("admm_preset", p, &j);
  WriteChoice("admm_split", p, &j);
  if (!p.initial_path.empty()) j["initial_path"] = Points(p.initial_path);
  if (!p.via_points.empty()) j["via_points"] = Points(p.via_points);
  if (!p.obstacles.empty()) {
    ojson obstacles = ojson::array();
    for (const Obstacle& o : p.obstacles) obstacles.push_back(ObstacleJson(o));
    j["obstacles"] = std::move(obstacles);
  }
  if (p.map) j["map"] = MapJson(*p.map);
  return j.dump(indent);
}

}  // namespace tebvs
