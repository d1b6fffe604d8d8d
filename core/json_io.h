// Reading problems and writing results in the formats of
// ../shared/spec/problem-format.md: core/problem_json.h (ParseProblem,
// LoadProblemFile) and core/result_json.h (ResultToJson). This header includes
// both, for code written before they were split; new code includes the one it
// needs.
#ifndef TEBVS_CORE_JSON_IO_H_
#define TEBVS_CORE_JSON_IO_H_

#include "core/file_io.h"
#include "core/problem.h"
#include "core/problem_json.h"
#include "core/result.h"
#include "core/result_json.h"
#include "core/status.h"

#endif  // TEBVS_CORE_JSON_IO_H_
