// Autodiff instantiation of the time-optimality term.
#include "costs/time_optimal.h"

#include "costs/constraint_forms.h"

namespace tebvs {

ceres::CostFunction* TimeOptimalCost::Create(double weight) {
  return new InlineAutoDiffCost<TimeOptimalCost, 1, 1>(TimeOptimalCost(weight));
}

}  // namespace tebvs
