// Reading problems and writing results in the formats of
// docs/formats.md. Every error names the JSON path of the
// offending field and what was expected, e.g.
// "/obstacles/3/radius: must be > 0, got -1"; unknown keys are errors.
#ifndef TEBVS_CORE_JSON_IO_H_
#define TEBVS_CORE_JSON_IO_H_

#include <string>

#include "tebvs/core/file_io.h"
#include "tebvs/core/problem.h"
#include "tebvs/core/result.h"
#include "tebvs/core/status.h"

namespace tebvs {

// Parses a problem from JSON text. `base_dir` resolves relative paths
// (map.yaml). Messages: "<json path>: <what was expected>".
StatusOr<Problem> ParseProblem(const std::string& text,
                               const std::string& base_dir = ".");

// Reads and parses a problem file. Messages: "<file>: <json path>: <what was
// expected>".
StatusOr<Problem> LoadProblemFile(const std::string& path);

// The result as JSON text (pretty-printed with `indent` spaces; -1 for one
// line).
std::string ResultToJson(const Result& result, int indent = 1);

}  // namespace tebvs

#endif  // TEBVS_CORE_JSON_IO_H_
