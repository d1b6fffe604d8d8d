// Via-point attraction (teb_local_planner's EdgeViaPoint): teb's error is the
// distance of the attached pose to the via-point with chi^2 = w dist^2; here
// the residual is the 2-vector
//   r = sqrt(2 weight_viapoint) * (x - via_x, y - via_y),   1/2 |r|^2 = w
//   dist^2.
// Which pose a via-point is attached to (nearest; ordered or not) is the
// assembly's business.
#ifndef TEBVS_COSTS_VIA_POINT_H_
#define TEBVS_COSTS_VIA_POINT_H_

#include <cmath>

#include "core/se2.h"

namespace ceres {
class CostFunction;
}

namespace tebvs {

class ViaPointCost {
 public:
  ViaPointCost(Vec2 via_point, double weight)
      : via_(via_point), sqrt_2w_(std::sqrt(2.0 * weight)) {}
  template <typename T>
  bool operator()(const T* pose, T* r) const {
    r[0] = sqrt_2w_ * (pose[0] - via_.x);
    r[1] = sqrt_2w_ * (pose[1] - via_.y);
    return true;
  }
  // Blocks: pose (3).
  static ceres::CostFunction* Create(Vec2 via_point, double weight);

 private:
  const Vec2 via_;        // [m]
  const double sqrt_2w_;  // sqrt(2 weight_viapoint)
};

}  // namespace tebvs

#endif  // TEBVS_COSTS_VIA_POINT_H_
