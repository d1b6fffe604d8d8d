// Shortest path (teb_local_planner's EdgeShortestPath): teb's error is the
// segment length |d| with chi^2 = w |d|^2; here the residual is the 2-vector
//   r = sqrt(2 weight_shortest_path) * (x_b - x_a, y_b - y_a),
// whose Ceres cost 1/2 |r|^2 = w |d|^2 is the same, without the kink of |d| at
// d = 0.
#ifndef TEBVS_COSTS_SHORTEST_PATH_H_
#define TEBVS_COSTS_SHORTEST_PATH_H_

#include <cmath>

namespace ceres {
class CostFunction;
}

namespace tebvs {

class ShortestPathCost {
 public:
  explicit ShortestPathCost(double weight)
      : sqrt_2w_(std::sqrt(2.0 * weight)) {}
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    r[0] = sqrt_2w_ * (b[0] - a[0]);
    r[1] = sqrt_2w_ * (b[1] - a[1]);
    return true;
  }
  // Blocks: pose a, pose b (3 each).
  static ceres::CostFunction* Create(double weight);

 private:
  const double sqrt_2w_;
};

}  // namespace tebvs

#endif  // TEBVS_COSTS_SHORTEST_PATH_H_
