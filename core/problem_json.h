// Reading problems in the format of ../shared/spec/problem-format.md. Every
// error names the JSON path of the offending field and what was expected, e.g.
// "/obstacles/3/radius: must be > 0, got -1"; unknown keys are errors.
#ifndef TEBVS_CORE_PROBLEM_JSON_H_
#define TEBVS_CORE_PROBLEM_JSON_H_

#include <string>
#include <vector>

#include "tebvs/core/problem.h"
#include "tebvs/core/status.h"

namespace tebvs {

// How a teb_local_planner parameter file (a ROS robot's
// teb_local_planner_params.yaml; docs/formats.md, "ROS parameter files") is
// read with a problem or scenario. Its values come before the document's own
// fields: defaults < the parameter file < JSON fields (< the program's flags).
struct RosParamsOptions {
  // A parameter file read instead of the document's "ros_params" (the
  // program's --ros_params), relative to the working directory; empty: the
  // document's own, if any.
  std::string file;
  // Keys that are not applied (not applicable, not built yet, unknown) are an
  // error instead of a warning.
  bool strict = false;
  // When set, receives one warning per parameter file with keys that were not
  // applied.
  std::vector<std::string>* warnings = nullptr;
  // When set, receives the path of every parameter file read.
  std::vector<std::string>* files_read = nullptr;
};

// Parses a problem from JSON text. `base_dir` resolves relative paths
// (map.yaml). Messages: "<json path>: <what was expected>".
StatusOr<Problem> ParseProblem(const std::string& text,
                               const std::string& base_dir = ".");

// Reads and parses a problem file. Messages: "<file>: <json path>: <what was
// expected>".
StatusOr<Problem> LoadProblemFile(const std::string& path);

// The same with a teb_local_planner parameter file: the document's
// "ros_params" (relative to its folder) or `ros.file`. An error in
// `ros.file` names that file alone: "<yaml>: <key>: <what was expected>"; one
// in the document's names both: "<file>: /ros_params: <yaml>: <key>: ...".
StatusOr<Problem> ParseProblem(const std::string& text,
                               const std::string& base_dir,
                               const RosParamsOptions& ros);
StatusOr<Problem> LoadProblemFile(const std::string& path,
                                  const RosParamsOptions& ros);

// The problem as problem-file JSON (pretty-printed with `indent` spaces; -1
// for one line): every option written out, numbers to the last bit, so that
// ParseProblem(ProblemToJson(p)) gives back `p` and plans the same result
// (replaying a cycle of a live loop or a simulation with `tebvs solve`). A map
// still named by its YAML file is written as that name; scene_version is not
// part of the format.
std::string ProblemToJson(const Problem& problem, int indent = 1);

}  // namespace tebvs

#endif  // TEBVS_CORE_PROBLEM_JSON_H_
