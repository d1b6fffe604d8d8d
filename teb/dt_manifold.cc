// DtLowerBoundManifold.
#include "teb/dt_manifold.h"

#include <algorithm>
#include <cmath>

namespace tebvs {

double DtLowerBoundManifold::Margin(double x) const {
  return std::max(x - dt_min_, 1e-12);
}

bool DtLowerBoundManifold::Plus(const double* x, const double* delta,
                                double* x_plus_delta) const {
  if (delta[0] >= 0.0) {
    x_plus_delta[0] = x[0] + delta[0];
  } else {
    const double m = Margin(x[0]);
    x_plus_delta[0] = dt_min_ + m * std::exp(delta[0] / m);
  }
  return true;
}

bool DtLowerBoundManifold::PlusJacobian(const double* /*x*/,
                                        double* jacobian) const {
  jacobian[0] = 1.0;
  return true;
}

bool DtLowerBoundManifold::Minus(const double* y, const double* x,
                                 double* y_minus_x) const {
  if (y[0] >= x[0]) {
    y_minus_x[0] = y[0] - x[0];
  } else {
    const double m = Margin(x[0]);
    y_minus_x[0] = m * std::log(std::max(y[0] - dt_min_, 1e-300) / m);
  }
  return true;
}

bool DtLowerBoundManifold::MinusJacobian(const double* /*x*/,
                                         double* jacobian) const {
  jacobian[0] = 1.0;
  return true;
}

}  // namespace tebvs
