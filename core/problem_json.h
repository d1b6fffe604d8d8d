// Reading problems in the format of ../shared/spec/problem-format.md. Every
// error names the JSON path of the offending field and what was expected, e.g.
// "/obstacles/3/radius: must be > 0, got -1"; unknown keys are errors.
#ifndef TEBVS_CORE_PROBLEM_JSON_H_
#define TEBVS_CORE_PROBLEM_JSON_H_

#include <string>

#include "tebvs/core/problem.h"
#include "tebvs/core/status.h"

namespace tebvs {

// Parses a problem from JSON text. `base_dir` resolves relative paths
// (map.yaml). Messages: "<json path>: <what was expected>".
StatusOr<Problem> ParseProblem(const std::string& text,
                               const std::string& base_dir = ".");

// Reads and parses a problem file. Messages: "<file>: <json path>: <what was
// expected>".
StatusOr<Problem> LoadProblemFile(const std::string& path);

// The problem as problem-file JSON (pretty-printed with `indent` spaces; -1
// for one line): every option written out, numbers to the last bit, so that
// ParseProblem(ProblemToJson(p)) gives back `p` and plans the same result
// (replaying a cycle of a live loop or a simulation with `tebvs solve`). A map
// still named by its YAML file is written as that name; scene_version is not
// part of the format.
std::string ProblemToJson(const Problem& problem, int indent = 1);

}  // namespace tebvs

#endif  // TEBVS_CORE_PROBLEM_JSON_H_
