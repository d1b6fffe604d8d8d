// Option structs of the planner, with teb_local_planner's parameter names and
// defaults. Every numeric and boolean field comes from its one row in
// core/option_table.h, which also makes its registry row (core/parameters.h:
// range, doc, JSON path, flag); ValidateConfig() checks ranges and the
// cross-field rules and names the offending field by its JSON path. The
// name options (kinematics, the footprint's type, admm.preset, admm.split,
// and Problem::method) are typed fields here, each with its row in
// TEBVS_CHOICE_OPTIONS (allowed names, JSON path, flag, doc).
#ifndef TEBVS_CORE_OPTIONS_H_
#define TEBVS_CORE_OPTIONS_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tebvs/core/option_table.h"
#include "tebvs/core/se2.h"
#include "tebvs/core/status.h"

// A field of an option struct, from its row in core/option_table.h.
#define TEBVS_OPTION_FIELD(member, section, type, name, default_value, min, \
                           max, min_exclusive, doc)                         \
  type name = default_value;

namespace tebvs {

// Every name of the enum E in enumerator order, from its ToString function:
// to_name(0) .. to_name(last). The allowed values of the enum options
// (core/option_table.h, TEBVS_CHOICE_OPTIONS).
template <typename E>
std::vector<std::string> EnumNames(const char* (*to_name)(E), E last) {
  std::vector<std::string> names;
  for (int i = 0; i <= static_cast<int>(last); ++i)
    names.push_back(to_name(static_cast<E>(i)));
  return names;
}

enum class Kinematics { kDiffDrive, kCarLike, kOmni };
const char* KinematicsName(Kinematics k);  // "diff_drive", "car_like", "omni"
std::optional<Kinematics> KinematicsFromName(std::string_view name);

// The robot's outline in its own frame (plain geometry; collision/ turns it
// into shapes).
struct FootprintSpec {
  enum class Type { kPoint, kCircle, kTwoCircles, kLine, kPolygon };
  Type type = Type::kPoint;
  double radius = 0.0;        // circle
  double front_offset = 0.0;  // two_circles: centres on the x axis
  double front_radius = 0.0;
  double rear_offset = 0.0;
  double rear_radius = 0.0;
  Vec2 line_start;  // line
  Vec2 line_end;
  std::vector<Vec2> vertices;  // polygon, robot frame
};
const char* FootprintTypeName(FootprintSpec::Type t);  // "point", "circle", ...
std::optional<FootprintSpec::Type> FootprintTypeFromName(std::string_view name);

struct RobotOptions {
  Kinematics kinematics = Kinematics::kDiffDrive;
  FootprintSpec footprint;
  TEBVS_ROBOT_OPTIONS(TEBVS_OPTION_FIELD)
};

struct TrajectoryOptions {
  TEBVS_TRAJECTORY_OPTIONS(TEBVS_OPTION_FIELD)
};

struct ObstacleOptions {
  TEBVS_OBSTACLE_OPTIONS(TEBVS_OPTION_FIELD)
};

// The turning direction the band's first segments prefer (teb_local_planner's
// RotType, set by its oscillation recovery): none, left (counter-clockwise),
// right.
enum class RotDir { kNone, kLeft, kRight };
const char* RotDirName(RotDir d);  // "none", "left", "right"
std::optional<RotDir> RotDirFromName(std::string_view name);

struct OptimizationOptions {
  RotDir prefer_rotdir = RotDir::kNone;
  TEBVS_OPTIMIZATION_OPTIONS(TEBVS_OPTION_FIELD)
};

// Planning in distinctive topologies (homotopy/class_planner.h).
struct HomotopyOptions {
  TEBVS_HOMOTOPY_OPTIONS(TEBVS_OPTION_FIELD)
};

// The names admm.preset takes ("paper": split velocity only); "" is none.
std::vector<std::string> AdmmPresetNames();

struct AdmmOptions {
  std::string preset;  // "" or one of AdmmPresetNames()
  std::vector<std::string>
      split;  // families to split; empty with no preset: all
  TEBVS_ADMM_OPTIONS(TEBVS_OPTION_FIELD)
};

// The DWA baseline of `tebvs simulate` (sim/dwa.h), with ROS
// dwa_local_planner's parameter names and defaults. Path and goal distances are
// metres (ROS: costmap cells times the resolution, the same thing).
struct DwaOptions {
  TEBVS_DWA_OPTIONS(TEBVS_OPTION_FIELD)
};

// teb_local_planner's recovery group (teb/recovery.h) and the divergence
// check of a plan.
struct RecoveryOptions {
  TEBVS_RECOVERY_OPTIONS(TEBVS_OPTION_FIELD)
};

// The closed-loop simulation of a scenario (sim/simulator.h).
struct SimulationOptions {
  TEBVS_SIMULATION_OPTIONS(TEBVS_OPTION_FIELD)
};

// Solver choices that are implementation details rather than TEB parameters:
// the problem file's "solver" section, or fixed for a planner by
// Planner(SolverSettings) (teb/planner.h).
struct SolverSettings {
  TEBVS_SOLVER_OPTIONS(TEBVS_OPTION_FIELD)
};

enum class Method { kTeb, kTebVs };
const char* MethodName(Method m);  // "teb", "teb_vs"
std::optional<Method> MethodFromName(std::string_view name);

// Everything that tunes a plan: one struct per section of the problem file.
struct PlannerConfig {
  RobotOptions robot;
  TrajectoryOptions trajectory;
  ObstacleOptions obstacles;
  OptimizationOptions optimization;
  AdmmOptions admm;
  HomotopyOptions homotopy;
  DwaOptions dwa;
  RecoveryOptions recovery;
  SimulationOptions simulation;  // read from scenarios only
  SolverSettings solver;
};

// Ranges of every registered parameter, then the cross-field rules:
// dt_hysteresis < dt_ref, dt_min < dt_ref - dt_hysteresis, penalty_epsilon <
// max_vel_x, min_samples <= max_samples, car_like needs min_turning_radius > 0,
// omni needs max_vel_y > 0, footprint geometry not degenerate. The message
// names the field by its JSON path.
Status ValidateConfig(const PlannerConfig& config);

// Formats a number for messages and help: shortest of %.10g.
std::string FormatNumber(double value);

}  // namespace tebvs

#endif  // TEBVS_CORE_OPTIONS_H_
