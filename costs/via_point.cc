// Autodiff instantiation of the via-point term.
#include "costs/via_point.h"

#include "ceres/autodiff_cost_function.h"

namespace tebvs {

ceres::CostFunction* ViaPointCost::Create(Vec2 via_point, double weight) {
  return new ceres::AutoDiffCostFunction<ViaPointCost, 2, 3>(
      new ViaPointCost(via_point, weight));
}

}  // namespace tebvs
