// String form of Status.
#include "core/status.h"

#include <cstdio>
#include <cstdlib>

namespace tebvs {

std::string Status::ToString() const {
  const char* name = "OK";
  switch (code_) {
    case StatusCode::kOk:
      return "OK";
    case StatusCode::kInvalidArgument:
      name = "INVALID_ARGUMENT";
      break;
    case StatusCode::kFailedPrecondition:
      name = "FAILED_PRECONDITION";
      break;
    case StatusCode::kNotFound:
      name = "NOT_FOUND";
      break;
    case StatusCode::kInternal:
      name = "INTERNAL";
      break;
  }
  return std::string(name) + ": " + message_;
}

void DieOnBadStatusOrAccess(const Status& status) {
  std::fprintf(stderr, "tebvs: StatusOr::value() on an error: %s\n",
               status.ToString().c_str());
  std::abort();
}

}  // namespace tebvs
