// Reading problems and writing results in the formats of
// ../shared/spec/problem-format.md: core/problem_json.h (ParseProblem,
// LoadProblemFile) and core/result_json.h (ResultToJson). This header includes
// both, for code written before they were split; new code includes the one it
// needs.
#ifndef TEBVS_CORE_JSON_IO_H_
#define TEBVS_CORE_JSON_IO_H_

#include "tebvs/core/file_io.h"
#include "tebvs/core/problem.h"
#include "tebvs/core/problem_json.h"
#include "tebvs/core/result.h"
#include "tebvs/core/result_json.h"
#include "tebvs/core/status.h"

#endif  // TEBVS_CORE_JSON_IO_H_
