// Time optimality (teb_local_planner's EdgeTimeOptimal): the residual of one
// interval is
//   r = sqrt(2 weight_optimaltime) * dt,
// so the Ceres cost is weight_optimaltime * sum dt_i^2, teb_local_planner's
// chi^2. An objective term: one form, never split.
#ifndef TEBVS_COSTS_TIME_OPTIMAL_H_
#define TEBVS_COSTS_TIME_OPTIMAL_H_

#include <cmath>

namespace ceres {
class CostFunction;
}

namespace tebvs {

class TimeOptimalCost {
 public:
  explicit TimeOptimalCost(double weight) : sqrt_2w_(std::sqrt(2.0 * weight)) {}
  template <typename T>
  bool operator()(const T* dt, T* r) const {
    r[0] = sqrt_2w_ * dt[0];
    return true;
  }
  // Blocks: dt (1).
  static ceres::CostFunction* Create(double weight);

 private:
  const double sqrt_2w_;  // sqrt(2 weight_optimaltime)
};

}  // namespace tebvs

#endif  // TEBVS_COSTS_TIME_OPTIMAL_H_
