// teb_local_planner parameter files (the YAML a ROS robot's move_base loads,
// flat or under "TebLocalPlannerROS:"), read through the mapping table of
// core/teb_local_planner_table.h: each key of the same meaning becomes the
// tebvs field it maps to, the footprint_model a footprint; every other key is
// reported (not applicable, not built yet, homotopy classes, unknown).
// Internal: the problem and scenario readers use it (docs/formats.md, "ROS
// parameter files"); it includes nlohmann_json.
#ifndef TEBVS_CORE_ROS_PARAMS_H_
#define TEBVS_CORE_ROS_PARAMS_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/problem_json.h"
#include "core/status.h"

namespace tebvs {

// How tebvs takes one teb_local_planner parameter.
enum class TebMappingKind {
  kSame,           // the tebvs parameter of the same name and meaning
  kRenamed,        // a tebvs parameter of the same meaning, another name
  kReplaced,       // a tebvs feature does its work; the value is not used
  kNotApplicable,  // ROS plumbing: topics, frames, plugins, visualization
  kNotYetBuilt,    // a behaviour tebvs does not have yet (issue 20)
  kHomotopy,       // homotopy-class planning (issue 19)
  kFootprint,      // footprint_model: the robot's footprint
};

// "same", "renamed", "replaced", "not applicable", "not yet built (issue
// 20)", "homotopy classes (issue 19)", "footprint".
const char* TebMappingKindName(TebMappingKind kind);

// One row of core/teb_local_planner_table.h.
struct TebMappingRow {
  const char* group;  // TebConfig's struct; "config" top level, "ros" outside
  const char* field;  // the name, also the YAML key
  TebMappingKind kind;
  const char* tebvs;  // the registry parameter (kSame, kRenamed), else ""
  const char* note;
};

// The rows, in the table's order. The table is immutable.
const std::vector<TebMappingRow>& TebLocalPlannerMapping();
const TebMappingRow* FindTebField(std::string_view field);

// A teb_local_planner YAML file mapped to problem-file JSON.
struct RosParamsOverlay {
  std::string file;  // as given
  // The problem sections it sets: robot (with footprint and kinematics),
  // trajectory, obstacle_options, optimization.
  nlohmann::json problem = nlohmann::json::object();
  // The scenario's simulation section (goal tolerances, lookahead).
  nlohmann::json simulation = nlohmann::json::object();
  // JSON path (from the problem's or scenario's root) -> "FILE: KEY".
  std::vector<std::pair<std::string, std::string>> origins;
  // Keys read but not applied, with the kind's name, in file order.
  std::vector<std::pair<std::string, std::string>> not_applied;
  std::vector<std::string> unknown;  // keys the table does not have
};

// Parses a teb_local_planner YAML text; `file` names it in messages: "FILE:
// TebLocalPlannerROS/max_vel_x: must be > 0, got -1", "FILE: invalid YAML:
// ...". Values are checked against the registry's ranges.
StatusOr<RosParamsOverlay> ParseRosParams(const std::string& text,
                                          const std::string& file);
// Reads (at most 64 MiB) and parses `path`.
StatusOr<RosParamsOverlay> LoadRosParams(const std::string& path);

// "FILE: not applied: not applicable: odom_topic, map_frame; not yet built
// (issue 20): free_goal_vel; unknown: min_vel_x", or "" when every key was
// applied.
std::string RosParamsReport(const RosParamsOverlay& overlay);

// Copies the keys of `from` into `to` where `to` has none: sections (objects
// at the top) key by key, the values in them whole (a footprint); a value `to`
// has wins.
void MergeMissing(const nlohmann::json& from, nlohmann::json* to);

// A message "PATH: what" whose PATH (or a parent of it) came from the file,
// with " (from FILE: KEY)" appended; other messages unchanged. `prefix` is put
// before the overlay's paths ("/problem" in a scenario).
std::string WithRosOrigin(const std::string& message,
                          const RosParamsOverlay& overlay,
                          const std::string& prefix = "");

// The reading of one document's parameter file (json_fields::ReadProblem and
// the scenario reader): `flag` the file of RosParamsOptions::file, already
// read, or nullptr; `used` receives the file applied.
struct RosParamsContext {
  const RosParamsOverlay* flag = nullptr;
  bool strict = false;
  RosParamsOverlay* used = nullptr;
  bool applied = false;  // set when `used` holds a file
};

// `doc` (a problem object, or with `scenario` a scenario) with its parameter
// file's values merged in where it has none and "ros_params" removed; the file
// is the context's flag file, else the document's "ros_params" resolved
// against `base_dir`. Errors are thrown as json_fields::JsonError at
// "/ros_params" (or at the root for the flag's file).
nlohmann::json ApplyRosParams(const nlohmann::json& doc,
                              const std::string& base_dir, bool scenario,
                              RosParamsContext* context);

// RosParamsOptions::file read into `flag` (nothing when empty) and, when
// strict, checked for keys not applied: its messages name it alone.
Status LoadRosParamsFlagFile(const RosParamsOptions& options,
                             std::optional<RosParamsOverlay>* flag);

// Reports a document's applied file: its warning (RosParamsReport) and its
// path into `options`.
void ReportRosParams(const RosParamsContext& context,
                     const RosParamsOptions& options);

}  // namespace tebvs

#endif  // TEBVS_CORE_ROS_PARAMS_H_
