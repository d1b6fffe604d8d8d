// A consumer of the installed package (test/package/consumer.cmake): problems
// built in code get the errors their JSON form gets, from ParseProblem and from
// Planner::Plan alike; then a short receding-horizon loop with classic TEB and
// TEB-VS that sends only safe commands. Exits non-zero on any mismatch.
#include <tebvs/tebvs.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "core/options.h"     // the consumer's own, not tebvs's
#include "nlohmann/json.hpp"  // the consumer's own nlohmann_json "99.0.0"

// The bundled nlohmann's exception tag (see include/nlohmann/json.hpp).
std::string nlohmann::detail::exception::name(const std::string& ename,
                                              int id_) {
  return "CONSUMER-NLOHMANN-99 " + ename + std::to_string(id_) + " ";
}

namespace {

int failures = 0;

void Expect(bool ok, const std::string& what) {
  if (ok) return;
  std::fprintf(stderr, "FAIL: %s\n", what.c_str());
  ++failures;
}

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

tebvs::Problem Base() {
  tebvs::Problem p;
  p.start.pose = tebvs::Pose2(0, 0, 0);
  p.goal.pose = tebvs::Pose2(3, 0, 0);
  return p;
}

const char* kBaseJson =
    R"("start": {"x": 0, "y": 0, "theta": 0},
       "goal": {"x": 3, "y": 0, "theta": 0}, "robot": {})";

// The JSON path a message starts with ("/obstacles/3/center/0").
std::string PathOf(const std::string& message) {
  return message.substr(0, message.find(':'));
}

// How far the code form's error must agree with the JSON form's.
enum class Agree {
  kMessage,  // the same message
  // JSON has no NaN; its nearest form, 1e999, is refused by the parser
  // ("number overflow"), before any field is looked at.
  kRefusedOnly,
};

// `p` built in code and `json_members` (added to the base problem's JSON) must
// both be refused; the code form's message must start with `expected_path`,
// from ValidateProblem and Planner::Plan alike.
void ExpectSameError(const std::string& name, const tebvs::Problem& p,
                     const std::string& json_members, Agree agree,
                     const std::string& expected_path) {
  const std::string json =
      "{" + std::string(kBaseJson) + ", " + json_members + "}";
  tebvs::StatusOr<tebvs::Problem> parsed = tebvs::ParseProblem(json);
  tebvs::Status validated = tebvs::ValidateProblem(p);
  tebvs::Planner planner = tebvs::MakePlanner();
  tebvs::StatusOr<tebvs::Result> planned = planner.Plan(p);
  Expect(!parsed.ok(), name + ": the JSON form was accepted");
  Expect(!validated.ok(), name + ": ValidateProblem accepted the code form");
  Expect(!planned.ok(), name + ": Plan accepted the code form");
  if (parsed.ok() || validated.ok() || planned.ok()) return;
  const std::string& from_json = parsed.status().message();
  const std::string& from_code = validated.message();
  std::printf("%s\n  code: %s\n  JSON: %s\n", name.c_str(), from_code.c_str(),
              from_json.c_str());
  Expect(planned.status().message() == from_code,
         name + ": Plan said '" + planned.status().message() + "'");
  Expect(PathOf(from_code) == expected_path,
         name + ": expected the path " + expected_path);
  if (agree == Agree::kMessage)
    Expect(from_code == from_json, name + ": messages differ");
}

void RejectedCases() {
  tebvs::Problem p = Base();
  tebvs::Obstacle circle;
  circle.type = tebvs::Obstacle::Type::kCircle;
  circle.position = {kNan, 1};
  circle.radius = 0.2;
  tebvs::Obstacle point;
  point.position = {5, 5};
  p.obstacles = {point, point, point, circle};
  const std::string points =
      R"({"type": "point", "position": [5, 5]}, {"type": "point", "position": [5, 5]},
         {"type": "point", "position": [5, 5]}, )";
  ExpectSameError(
      "obstacle x = NaN", p,
      R"("obstacles": [)" + points +
          R"({"type": "circle", "center": [1e999, 1], "radius": 0.2}])",
      Agree::kRefusedOnly, "/obstacles/3/center/0");

  p.obstacles[3].position = {1, 1};
  p.obstacles[3].radius = -1;
  ExpectSameError("negative radius", p,
                  R"("obstacles": [)" + points +
                      R"({"type": "circle", "center": [1, 1], "radius": -1}])",
                  Agree::kMessage, "/obstacles/3/radius");

  p = Base();
  tebvs::Obstacle segment;
  segment.type = tebvs::Obstacle::Type::kSegment;
  segment.start = segment.end = {1, 1};
  p.obstacles = {segment};
  ExpectSameError(
      "zero-length segment", p,
      R"("obstacles": [{"type": "segment", "start": [1, 1], "end": [1, 1]}])",
      Agree::kMessage, "/obstacles/0/end");

  p = Base();
  tebvs::Obstacle polygon;
  polygon.type = tebvs::Obstacle::Type::kPolygon;
  polygon.vertices = {{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}};
  p.obstacles = {polygon};
  ExpectSameError(
      "non-convex polygon", p,
      R"("obstacles": [{"type": "polygon", "vertices": [[0, 0], [2, 0], [1, 0.2], [2, 2], [0, 2]]}])",
      Agree::kMessage, "/obstacles/0/vertices");

  p = Base();
  p.via_points = {{1, 1}, {kNan, 0}};
  ExpectSameError("via-point NaN", p, R"("via_points": [[1, 1], [1e999, 0]])",
                  Agree::kRefusedOnly, "/via_points/1/0");

  p = Base();
  p.initial_path = {{0, 0}, {1, kNan}, {3, 0}};
  ExpectSameError("initial path NaN", p,
                  R"("initial_path": [[0, 0], [1, 1e999], [3, 0]])",
                  Agree::kRefusedOnly, "/initial_path/1/1");

  // Caught before any cell is read (AddressSanitizer sees every read).
  p = Base();
  tebvs::MapSpec map;
  map.resolution = 0.05;
  map.width = 10;
  map.height = 10;
  map.data.assign(50, 0);
  p.map = map;
  std::string cells;
  for (int i = 0; i < 50; ++i) cells += i ? ", 0" : "0";
  ExpectSameError(
      "map data too short", p,
      R"("map": {"resolution": 0.05, "origin": [0, 0], "width": 10, "height": 10, "data": [)" +
          cells + "]}",
      Agree::kMessage, "/map/data");

  p.map->data.assign(100, 0);
  p.map->resolution = 0;
  cells += ", " + cells;  // 100 cells
  ExpectSameError(
      "map resolution 0", p,
      R"("map": {"resolution": 0, "origin": [0, 0], "width": 10, "height": 10, "data": [)" +
          cells + "]}",
      Agree::kMessage, "/map/resolution");
}

// The library's JSON errors come from its own nlohmann_json, not this
// program's "99.0.0".
void OwnJsonCopy() {
  nlohmann::json mine;
  mine["library"] = "tebvs";
  Expect(mine.dump() == R"({"library":"tebvs"})", "the bundled json works");
  tebvs::StatusOr<tebvs::Problem> bad = tebvs::ParseProblem("{\"start\": ");
  Expect(!bad.ok(), "truncated JSON accepted");
  if (bad.ok()) return;
  std::printf("truncated JSON: %s\n", bad.status().message().c_str());
  Expect(bad.status().message().find("CONSUMER-NLOHMANN") == std::string::npos,
         "the library called this program's nlohmann_json: " +
             bad.status().message());
}

// A few control cycles: the robot moves by the command, the planner keeps its
// band (warm start), one circle moves across; only safe commands are sent.
void Loop(tebvs::Method method, int cycles) {
  tebvs::Problem p = Base();
  p.method = method;
  p.goal.pose = tebvs::Pose2(4, 0, 0);
  tebvs::Obstacle moving;
  moving.type = tebvs::Obstacle::Type::kCircle;
  moving.position = {2.5, 2.0};
  moving.radius = 0.2;
  moving.dynamic = true;
  moving.velocity = {0, -0.1};
  p.obstacles = {moving};
  tebvs::Planner planner = tebvs::MakePlanner();
  const double dt = 0.2;
  for (int cycle = 0; cycle < cycles; ++cycle) {
    tebvs::StatusOr<tebvs::Result> r = planner.Plan(p);
    Expect(r.ok(), "Plan failed: " + r.status().message());
    if (!r.ok()) return;
    const tebvs::Result& result = r.value();
    const tebvs::VelocityCommand& cmd = result.command;
    std::printf("%s cycle %d: %s feasible=%d safe=%d v=%.3f omega=%.3f\n",
                tebvs::MethodName(method), cycle,
                tebvs::PlanStatusName(result.status), result.feasible, cmd.safe,
                cmd.v, cmd.omega);
    Expect(result.trajectory.size() >= 2, "no trajectory");
    Expect(cmd.safe ==
               (result.status != tebvs::PlanStatus::kFailed && result.feasible),
           "safe disagrees with status and feasible");
    if (!cmd.safe) {
      Expect(cmd.v == 0 && cmd.omega == 0 && !cmd.reason.empty(),
             "an unsafe command that moves");
      planner.Reset();
    }
    // Move the robot and the obstacle by one cycle.
    const tebvs::Pose2& q = p.start.pose;
    p.start.pose = tebvs::Pose2(q.x() + cmd.v * std::cos(q.theta()) * dt,
                                q.y() + cmd.v * std::sin(q.theta()) * dt,
                                q.theta() + cmd.omega * dt);
    p.start.v = cmd.v;
    p.start.omega = cmd.omega;
    p.obstacles[0].position.y += moving.velocity.y * dt;
  }
  Expect(p.start.pose.x() > 0.05, "the robot did not move");
}

}  // namespace

int main() {
  RejectedCases();
  OwnJsonCopy();
  const consumer::Options options;
  Loop(tebvs::Method::kTeb, options.cycles);
  Loop(tebvs::Method::kTebVs, options.cycles);
  if (failures) {
    std::fprintf(stderr, "%d failures\n", failures);
    return 1;
  }
  std::printf("package consumer: all checks passed\n");
  return 0;
}
