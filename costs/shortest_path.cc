// Autodiff instantiation of the shortest-path term.
#include "costs/shortest_path.h"

#include "ceres/autodiff_cost_function.h"

namespace tebvs {

ceres::CostFunction* ShortestPathCost::Create(double weight) {
  return new ceres::AutoDiffCostFunction<ShortestPathCost, 2, 3, 3>(
      new ShortestPathCost(weight));
}

}  // namespace tebvs
