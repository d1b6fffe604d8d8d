// Keeping every time interval above dt_min > 0 without parameter bounds. Ceres
// switches Levenberg-Marquardt to projected steps with extra evaluations when a
// block has bounds
// (../shared/docs/dependency-notes.md); this 1-D manifold keeps dt > dt_min by
// construction instead:
//   Plus(x, d) = x + d                                  for d >= 0
//              = dt_min + (x - dt_min) exp(d / (x - dt_min))   for d < 0
// It is C1 at d = 0 with PlusJacobian = 1, so the solver sees the ordinary
// tangent space and a step towards dt_min slows down exponentially instead of
// crossing it. The choice between this and SetParameterLowerBound is measured
// in bench/teb_bench.cc.
#ifndef TEBVS_TEB_DT_MANIFOLD_H_
#define TEBVS_TEB_DT_MANIFOLD_H_

#include "ceres/manifold.h"

namespace tebvs {

class DtLowerBoundManifold : public ceres::Manifold {
 public:
  explicit DtLowerBoundManifold(double dt_min) : dt_min_(dt_min) {}
  int AmbientSize() const override { return 1; }
  int TangentSize() const override { return 1; }
  bool Plus(const double* x, const double* delta,
            double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x,
             double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;

 private:
  double Margin(double x) const;
  const double dt_min_;  // [s]
};

}  // namespace tebvs

#endif  // TEBVS_TEB_DT_MANIFOLD_H_
