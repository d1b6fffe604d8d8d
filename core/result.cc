// The string forms of a result's enums (see core/result.h).
#include "core/result.h"

namespace tebvs {

const char* PlanStatusName(PlanStatus s) {
  switch (s) {
    case PlanStatus::kConverged:
      return "converged";
    case PlanStatus::kIterationLimit:
      return "iteration_limit";
    case PlanStatus::kTimeLimit:
      return "time_limit";
    case PlanStatus::kInfeasible:
      return "infeasible";
    case PlanStatus::kFailed:
      return "failed";
  }
  return "?";
}

}  // namespace tebvs
