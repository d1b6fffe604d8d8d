// Writing a plan's result in the format of ../shared/spec/problem-format.md
// ("Result").
#ifndef TEBVS_CORE_RESULT_JSON_H_
#define TEBVS_CORE_RESULT_JSON_H_

#include <string>

#include "tebvs/core/result.h"

namespace tebvs {

// The result as JSON text (pretty-printed with `indent` spaces; -1 for one
// line).
std::string ResultToJson(const Result& result, int indent = 1);

}  // namespace tebvs

#endif  // TEBVS_CORE_RESULT_JSON_H_
