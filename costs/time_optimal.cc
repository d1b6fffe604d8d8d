// Autodiff instantiation of the time-optimality term.
#include "costs/time_optimal.h"

#include "ceres/autodiff_cost_function.h"

namespace tebvs {

ceres::CostFunction* TimeOptimalCost::Create(double weight) {
  return new ceres::AutoDiffCostFunction<TimeOptimalCost, 1, 1>(
      new TimeOptimalCost(weight));
}

}  // namespace tebvs
