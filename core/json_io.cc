// JSON problem reader and result writer. Inside this file errors are thrown as
// JsonError and caught at the two entry points, where they become a Status
// carrying the JSON path.
#include "core/json_io.h"

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/geometry.h"
#include "core/parameters.h"
#include "core/scenario.h"
#include "core/strict_json.h"
#include "core/validate.h"

namespace tebvs {
namespace {

using nlohmann::json;

struct JsonError {
  std::string path;
  std::string what;
};

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw JsonError{path.empty() ? "/" : path, what};
}

std::string Describe(const json& v) {
  switch (v.type()) {
    case json::value_t::string:
      return "string " + ClipForMessage(v.dump());
    case json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case json::value_t::null:
      return "null";
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return FormatNumber(v.get<double>());
    default:
      return "an unsupported value";
  }
}

std::string Join(std::initializer_list<const char*> names) {
  std::string out;
  for (const char* n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

const json& Object(const json& v, const std::string& path) {
  if (!v.is_object()) Fail(path, "expected an object, got " + Describe(v));
  return v;
}

void CheckKeys(const json& obj, const std::string& path,
               std::initializer_list<const char*> allowed) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (!known)
      Fail(path + "/" + ClipForMessage(it.key(), 40),
           "unknown key (expected one of: " + Join(allowed) + ")");
  }
}

const json& Require(const json& obj, const char* key, const std::string& path) {
  auto it = obj.find(key);
  if (it == obj.end()) Fail(path + "/" + key, "missing required field");
  return *it;
}

double Number(const json& v, const std::string& path) {
  if (!v.is_number()) Fail(path, "expected a number, got " + Describe(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) Fail(path, "expected a finite number");
  return d;
}

double OptionalNumber(const json& obj, const char* key, const std::string& path,
                      double dflt) {
  auto it = obj.find(key);
  return it == obj.end() ? dflt : Number(*it, path + "/" + key);
}

double Positive(const json& v, const std::string& path) {
  const double d = Number(v, path);
  if (!(d > 0)) Fail(path, "must be > 0, got " + FormatNumber(d));
  return d;
}

int Integer(const json& v, const std::string& path) {
  const double d = Number(v, path);
  if (d != std::floor(d) || std::abs(d) > 2e9) {
    Fail(path, "expected an integer, got " + Describe(v));
  }
  return static_cast<int>(d);
}

std::string String(const json& v, const std::string& path) {
  if (!v.is_string()) Fail(path, "expected a string, got " + Describe(v));
  return v.get<std::string>();
}

Vec2 Point(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2)
    Fail(path, "expected [x, y], got " + Describe(v));
  return {Number(v[0], path + "/0"), Number(v[1], path + "/1")};
}

std::vector<Vec2> Points(const json& v, const std::string& path,
                         size_t min_count, const char* what,
                         size_t max_count = ProblemLimits::kMaxPathPoints,
                         const char* max_what = "points") {
  if (!v.is_array())
    Fail(path, "expected an array of [x, y], got " + Describe(v));
  // Counted before anything is read (ValidateProblem checks the same).
  if (v.size() > max_count)
    Fail(path, "at most " + std::to_string(max_count) + " " + max_what +
                   " (docs/formats.md, Limits), got " +
                   std::to_string(v.size()));
  if (v.size() < min_count) {
    Fail(path, "expected at least " + std::to_string(min_count) + " " + what +
                   ", got " + std::to_string(v.size()));
  }
  std::vector<Vec2> out;
  out.reserve(v.size());
  for (size_t i = 0; i < v.size(); ++i)
    out.push_back(Point(v[i], path + "/" + std::to_string(i)));
  return out;
}

// Polygons must be convex and simple (not decomposed): a clear error otherwise.
void CheckConvex(const std::vector<Vec2>& vertices, const std::string& path) {
  ConvexShape shape;
  Status s = MakeConvexPolygon(vertices, path, &shape);
  if (!s.ok()) throw JsonError{path, s.message().substr(path.size() + 2)};
}

Pose2 ReadPose(const json& obj, const std::string& path) {
  return Pose2(Number(Require(obj, "x", path), path + "/x"),
               Number(Require(obj, "y", path), path + "/y"),
               Number(Require(obj, "theta", path), path + "/theta"));
}

// Reads the registered parameters of one section; `extra` are the keys handled
// elsewhere.
void ReadSection(const json& obj, const char* section, const std::string& path,
                 std::initializer_list<const char*> extra,
                 PlannerConfig* config) {
  Object(obj, path);
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string key_path = path + "/" + ClipForMessage(it.key(), 40);
    bool handled = false;
    for (const char* e : extra) handled = handled || it.key() == e;
    if (handled) continue;
    const ParamInfo* p = FindParameter(section, it.key());
    if (p == nullptr) {
      std::string names;
      for (const ParamInfo& q : Parameters()) {
        if (std::string(q.section) == section)
          names += (names.empty() ? "" : ", ") + std::string(q.name);
      }
      for (const char* e : extra) names += ", " + std::string(e);
      Fail(key_path, "unknown key (expected one of: " + names + ")");
    }
    double value = 0.0;
    if (p->type == ParamType::kBool) {
      if (!it->is_boolean())
        Fail(key_path, "expected true or false, got " + Describe(*it));
      value = it->get<bool>() ? 1.0 : 0.0;
    } else {
      value = Number(*it, key_path);
    }
    Status s = SetParameter(*p, value, key_path, config);
    if (!s.ok())
      throw JsonError{key_path, s.message().substr(key_path.size() + 2)};
  }
}

FootprintSpec ReadFootprint(const json& v, const std::string& path) {
  Object(v, path);
  FootprintSpec f;
  const std::string type = String(Require(v, "type", path), path + "/type");
  if (type == "point") {
    CheckKeys(v, path, {"type"});
    f.type = FootprintSpec::Type::kPoint;
  } else if (type == "circle") {
    CheckKeys(v, path, {"type", "radius"});
    f.type = FootprintSpec::Type::kCircle;
    f.radius = Positive(Require(v, "radius", path), path + "/radius");
  } else if (type == "two_circles") {
    CheckKeys(
        v, path,
        {"type", "front_offset", "front_radius", "rear_offset", "rear_radius"});
    f.type = FootprintSpec::Type::kTwoCircles;
    f.front_offset =
        Number(Require(v, "front_offset", path), path + "/front_offset");
    f.front_radius =
        Positive(Require(v, "front_radius", path), path + "/front_radius");
    f.rear_offset =
        Number(Require(v, "rear_offset", path), path + "/rear_offset");
    f.rear_radius =
        Positive(Require(v, "rear_radius", path), path + "/rear_radius");
  } else if (type == "line") {
    CheckKeys(v, path, {"type", "start", "end"});
    f.type = FootprintSpec::Type::kLine;
    f.line_start = Point(Require(v, "start", path), path + "/start");
    f.line_end = Point(Require(v, "end", path), path + "/end");
    if (f.line_start.x == f.line_end.x && f.line_start.y == f.line_end.y) {
      Fail(path + "/end", "must differ from start");
    }
  } else if (type == "polygon") {
    CheckKeys(v, path, {"type", "vertices"});
    f.type = FootprintSpec::Type::kPolygon;
    f.vertices =
        Points(Require(v, "vertices", path), path + "/vertices", 3, "vertices",
               ProblemLimits::kMaxFootprintVertices, "vertices");
    CheckConvex(f.vertices, path + "/vertices");
  } else {
    Fail(path + "/type",
         "expected one of \"point\", \"circle\", \"two_circles\", \"line\", "
         "\"polygon\", got " +
             Describe(v["type"]));
  }
  return f;
}

void ReadRobot(const json& v, const std::string& path, PlannerConfig* config) {
  ReadSection(v, "robot", path, {"kinematics", "footprint"}, config);
  if (auto it = v.find("kinematics"); it != v.end()) {
    const std::string k = String(*it, path + "/kinematics");
    if (k == "diff_drive") {
      config->robot.kinematics = Kinematics::kDiffDrive;
    } else if (k == "car_like") {
      config->robot.kinematics = Kinematics::kCarLike;
    } else if (k == "omni") {
      config->robot.kinematics = Kinematics::kOmni;
    } else {
      Fail(path + "/kinematics",
           "expected one of \"diff_drive\", \"car_like\", \"omni\", got " +
               Describe(*it));
    }
  }
  if (auto it = v.find("footprint"); it != v.end()) {
    config->robot.footprint = ReadFootprint(*it, path + "/footprint");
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
    o.radius = Positive(Require(v, "radius", path), path + "/radius");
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
    o.vertices =
        Points(Require(v, "vertices", path), path + "/vertices", 3, "vertices",
               ProblemLimits::kMaxPolygonVertices, "vertices per polygon");
    CheckConvex(o.vertices, path + "/vertices");
  } else {
    Fail(path + "/type",
         "expected one of \"point\", \"circle\", \"segment\", \"polygon\", "
         "got " +
             Describe(v["type"]));
  }
  if (auto it = v.find("velocity"); it != v.end()) {
    o.velocity = Point(*it, path + "/velocity");
    o.dynamic = true;
  }
  return o;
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
  m.resolution = Positive(Require(v, "resolution", path), path + "/resolution");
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

void ReadAdmm(const json& v, const std::string& path, PlannerConfig* config) {
  ReadSection(v, "admm", path, {"preset", "split"}, config);
  if (auto it = v.find("preset"); it != v.end()) {
    const std::string p = String(*it, path + "/preset");
    if (p != "paper")
      Fail(path + "/preset", "expected \"paper\", got " + Describe(*it));
    config->admm.preset = p;
  }
  if (auto it = v.find("split"); it != v.end()) {
    if (!it->is_array())
      Fail(path + "/split",
           "expected an array of family names, got " + Describe(*it));
    static constexpr const char* kFamilies[] = {
        "velocity",       "angular_velocity",
        "acceleration",   "angular_acceleration",
        "clearance",      "dynamic_clearance",
        "turning_radius", "forward_drive",
        "kinematics"};
    for (size_t i = 0; i < it->size(); ++i) {
      const std::string p = path + "/split/" + std::to_string(i);
      const std::string name = String((*it)[i], p);
      bool known = false;
      for (const char* f : kFamilies) known = known || name == f;
      if (!known) {
        std::string all;
        for (const char* f : kFamilies)
          all += (all.empty() ? "" : ", ") + std::string(f);
        Fail(p, "expected a constraint family (" + all + "), got " +
                    Describe((*it)[i]));
      }
      config->admm.split.push_back(name);
    }
  }
}

Problem ReadProblem(const json& root, const std::string& base_dir) {
  Object(root, "");
  CheckKeys(root, "",
            {"start", "goal", "initial_path", "via_points", "robot",
             "obstacles", "map", "method", "trajectory", "obstacle_options",
             "optimization", "admm", "dwa"});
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
  ReadRobot(Require(root, "robot", ""), "/robot", &p.config);
  if (auto it = root.find("initial_path"); it != root.end()) {
    p.initial_path = Points(*it, "/initial_path", 2, "points");
  }
  if (auto it = root.find("via_points"); it != root.end()) {
    p.via_points =
        Points(*it, "/via_points", 0, "points", ProblemLimits::kMaxViaPoints);
  }
  if (auto it = root.find("obstacles"); it != root.end()) {
    if (!it->is_array())
      Fail("/obstacles",
           "expected an array of obstacles, got " + Describe(*it));
    if (it->size() > ProblemLimits::kMaxObstacles)
      Fail("/obstacles", "at most " +
                             std::to_string(ProblemLimits::kMaxObstacles) +
                             " obstacles (docs/formats.md, Limits), got " +
                             std::to_string(it->size()));
    for (size_t i = 0; i < it->size(); ++i) {
      p.obstacles.push_back(
          ReadObstacle((*it)[i], "/obstacles/" + std::to_string(i)));
    }
  }
  if (auto it = root.find("map"); it != root.end())
    p.map = ReadMap(*it, "/map", base_dir);
  if (auto it = root.find("method"); it != root.end()) {
    const std::string m = String(*it, "/method");
    if (m == "teb") {
      p.method = Method::kTeb;
    } else if (m == "teb_vs") {
      p.method = Method::kTebVs;
    } else {
      Fail("/method", "expected \"teb\" or \"teb_vs\", got " + Describe(*it));
    }
  }
  if (auto it = root.find("trajectory"); it != root.end()) {
    ReadSection(*it, "trajectory", "/trajectory", {}, &p.config);
  }
  if (auto it = root.find("obstacle_options"); it != root.end()) {
    ReadSection(*it, "obstacles", "/obstacle_options", {}, &p.config);
  }
  if (auto it = root.find("optimization"); it != root.end()) {
    ReadSection(*it, "optimization", "/optimization", {}, &p.config);
  }
  if (auto it = root.find("admm"); it != root.end())
    ReadAdmm(*it, "/admm", &p.config);
  if (auto it = root.find("dwa"); it != root.end()) {
    ReadSection(*it, "dwa", "/dwa", {}, &p.config);
  }
  return p;
}

// A scenario: ReadProblem's paths get the "/problem" prefix.
Scenario ReadScenario(const json& root, const std::string& base_dir) {
  Object(root, "");
  CheckKeys(root, "",
            {"name", "description", "source", "difficulty", "problem",
             "global_path", "simulation", "planners"});
  Scenario sc;
  if (auto it = root.find("name"); it != root.end())
    sc.name = String(*it, "/name");
  if (auto it = root.find("description"); it != root.end())
    sc.description = String(*it, "/description");
  if (auto it = root.find("source"); it != root.end())
    sc.source = String(*it, "/source");
  if (auto it = root.find("difficulty"); it != root.end()) {
    Object(*it, "/difficulty");
    for (auto d = it->begin(); d != it->end(); ++d)
      sc.difficulty[d.key()] = Number(*d, "/difficulty/" + d.key());
  }
  try {
    sc.problem = ReadProblem(Require(root, "problem", ""), base_dir);
  } catch (const JsonError& e) {
    throw JsonError{"/problem" + (e.path == "/" ? "" : e.path), e.what};
  }
  if (auto it = root.find("global_path"); it != root.end())
    sc.global_path = Points(*it, "/global_path", 2, "points");
  if (auto it = root.find("simulation"); it != root.end()) {
    ReadSection(*it, "simulation", "/simulation", {"seed", "noise"},
                &sc.problem.config);
    if (auto s = it->find("seed"); s != it->end()) {
      const double seed = Number(*s, "/simulation/seed");
      if (seed != std::floor(seed) || seed < 0 || seed > 9.0e15)
        Fail("/simulation/seed",
             "expected a whole number >= 0, got " + Describe(*s));
      sc.seed = static_cast<int64_t>(seed);
    }
    if (auto n = it->find("noise"); n != it->end())
      ReadSection(*n, "noise", "/simulation/noise", {}, &sc.problem.config);
  }
  if (auto it = root.find("planners"); it != root.end()) {
    if (!it->is_array() || it->empty())
      Fail("/planners",
           "expected a non-empty array of planner names, got " + Describe(*it));
    sc.planners.clear();
    for (size_t i = 0; i < it->size(); ++i) {
      const std::string p = "/planners/" + std::to_string(i);
      const std::string name = String((*it)[i], p);
      bool known = false;
      for (const std::string& k : KnownPlanners()) known = known || name == k;
      if (!known)
        Fail(p, "expected \"dwa\", \"teb\" or \"teb_vs\", got " +
                    Describe((*it)[i]));
      for (const std::string& q : sc.planners) {
        if (q == name) Fail(p, "planner \"" + name + "\" listed twice");
      }
      sc.planners.push_back(name);
    }
  }
  return sc;
}

// Parses `text` as JSON and reads it with `read` (which throws JsonError
// for a bad field); `what` names the document in other errors.
template <typename T, typename Read>
StatusOr<T> ParseDocument(const std::string& text, const char* what,
                          Read read) {
  json root;
  if (Status s = ParseStrictJson(text, &root); !s.ok()) return s;
  try {
    return read(root);
  } catch (const JsonError& e) {
    return InvalidArgumentError(e.path + ": " + e.what);
  } catch (const json::exception& e) {
    return InvalidArgumentError(std::string("invalid ") + what + ": " +
                                StripJsonExceptionPrefix(e.what()));
  }
}

}  // namespace

StatusOr<Problem> ParseProblem(const std::string& text,
                               const std::string& base_dir) {
  StatusOr<Problem> problem = ParseDocument<Problem>(
      text, "problem",
      [&](const json& root) { return ReadProblem(root, base_dir); });
  if (!problem.ok()) return problem;
  Status s = ValidateProblem(*problem);
  if (!s.ok()) return s;
  return problem;
}

std::string ScenarioMessage(const std::string& m) {
  // The simulation section sits at the scenario's root, the rest in its
  // problem.
  if (m.empty() || m[0] != '/' || m.rfind("/simulation", 0) == 0) return m;
  return "/problem" + m;
}

const std::vector<std::string>& KnownPlanners() {
  static const std::vector<std::string> kPlanners = {"dwa", "teb", "teb_vs"};
  return kPlanners;
}

StatusOr<Scenario> ParseScenario(const std::string& text,
                                 const std::string& base_dir) {
  StatusOr<Scenario> scenario = ParseDocument<Scenario>(
      text, "scenario",
      [&](const json& root) { return ReadScenario(root, base_dir); });
  if (!scenario.ok()) return scenario;
  Status s = ValidateProblem(scenario->problem);
  if (!s.ok()) return Status(s.code(), ScenarioMessage(s.message()));
  s = ValidatePath(scenario->global_path, "/global_path");
  if (!s.ok()) return s;
  return scenario;
}

namespace {

// Reads `path` and parses it with `parse(text, its folder)`; every message
// gets the file name in front.
template <typename T, typename Parse>
StatusOr<T> LoadFile(const std::string& path, Parse parse) {
  StatusOr<std::string> text = ReadFileLimited(path, kMaxJsonFileBytes);
  if (!text.ok()) return text.status();
  const size_t slash = path.find_last_of('/');
  const std::string dir =
      slash == std::string::npos ? "." : path.substr(0, slash);
  StatusOr<T> parsed = parse(*text, dir);
  if (!parsed.ok())
    return Status(parsed.status().code(),
                  path + ": " + parsed.status().message());
  return parsed;
}

}  // namespace

StatusOr<Scenario> LoadScenarioFile(const std::string& path) {
  return LoadFile<Scenario>(path, ParseScenario);
}

StatusOr<Problem> LoadProblemFile(const std::string& path) {
  return LoadFile<Problem>(path, ParseProblem);
}

std::string ResultToJson(const Result& r, int indent) {
  using ojson = nlohmann::ordered_json;
  ojson j;
  j["status"] = PlanStatusName(r.status);
  if (!r.message.empty()) j["message"] = r.message;
  j["method"] = MethodName(r.method);
  j["feasible"] = r.feasible;
  ojson traj = ojson::array();
  for (const TrajectoryPoint& p : r.trajectory) {
    traj.push_back({{"t", p.t},
                    {"x", p.x},
                    {"y", p.y},
                    {"theta", p.theta},
                    {"v", p.v},
                    {"vy", p.vy},
                    {"omega", p.omega}});
  }
  j["trajectory"] = std::move(traj);
  j["command"] = {{"v", r.command.v},
                  {"vy", r.command.vy},
                  {"omega", r.command.omega},
                  {"steering_angle", r.command.steering_angle},
                  {"safe", r.command.safe}};
  if (!r.command.safe) {
    j["command"]["reason"] = r.command.reason;
    j["band_command"] = {{"v", r.band_command.v},
                         {"vy", r.band_command.vy},
                         {"omega", r.band_command.omega},
                         {"steering_angle", r.band_command.steering_angle}};
  }
  j["duration"] = r.duration;
  j["min_clearance"] =
      r.min_clearance ? ojson(*r.min_clearance) : ojson(nullptr);
  const Violations& v = r.violations;
  j["violations"] = {{"velocity", v.velocity},
                     {"angular_velocity", v.angular_velocity},
                     {"acceleration", v.acceleration},
                     {"angular_acceleration", v.angular_acceleration},
                     {"kinematics", v.kinematics},
                     {"clearance", v.clearance},
                     {"clearance_at_poses", v.clearance_at_poses},
                     {"turning_radius", v.turning_radius}};
  const PlanStats& s = r.stats;
  ojson cost = ojson::object();
  for (const auto& [family, value] : s.cost) cost[family] = value;
  j["stats"] = {{"poses", s.poses},
                {"solve_time_ms", s.solve_time_ms},
                {"outer_iterations", s.outer_iterations},
                {"ceres_iterations", s.ceres_iterations},
                {"admm_iterations", s.admm_iterations},
                {"problem_builds", s.problem_builds},
                {"cost", std::move(cost)}};
  ojson hist = ojson::array();
  for (const AdmmIteration& h : r.admm_history) {
    hist.push_back({{"iteration", h.iteration},
                    {"augmented_lagrangian", h.augmented_lagrangian},
                    {"objective", h.objective},
                    {"primal_residual", h.primal_residual},
                    {"dual_residual", h.dual_residual},
                    {"rho", h.rho},
                    {"ceres_iterations", h.ceres_iterations}});
  }
  j["admm_history"] = std::move(hist);
  if (!r.warnings.empty()) j["warnings"] = r.warnings;
  return j.dump(indent) + "\n";
}

const char* PlanStatusName(PlanStatus s) {
  switch (s) {
    case PlanStatus::kConverged:
      return "converged";
    case PlanStatus::kIterationLimit:
      return "iteration_limit";
    case PlanStatus::kTimeLimit:
      return "time_limit";
    case PlanStatus::kInfeasible:
      return "infeasible";
    case PlanStatus::kFailed:
      return "failed";
  }
  return "?";
}

}  // namespace tebvs
