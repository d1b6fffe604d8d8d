// A cost function that can also write its Jacobian in the banded solver's
// window layout (teb/banded_lm.cc): the penalty costs (PenaltyCost,
// costs/constraint_forms.h) implement it, so the solver's common blocks skip
// the copy from Ceres's per-block layout (docs/design.md, "Four more trims").
#ifndef TEBVS_COSTS_WINDOW_JACOBIAN_H_
#define TEBVS_COSTS_WINDOW_JACOBIAN_H_

namespace tebvs {

class WindowJacobianCost {
 public:
  // What ceres::CostFunction::Evaluate gives with every Jacobian asked for,
  // the same values bit for bit, but the Jacobian placed by reversed window
  // column: dr_i / d(parameter block k)_a at rv[i * stride + first[k] - a].
  virtual bool EvaluateWindow(double const* const* parameters,
                              double* residuals, double* rv, int stride,
                              const int* first) const = 0;

 protected:
  ~WindowJacobianCost() = default;
};

}  // namespace tebvs

#endif  // TEBVS_COSTS_WINDOW_JACOBIAN_H_
