// Autodiff instantiation of the velocity term.
#include "costs/velocity.h"

#include "costs/constraint_forms.h"

namespace tebvs {

ceres::CostFunction* CreateVelocityPenalty(const VelocityConstraint& c,
                                           const PenaltySpec<4>& spec) {
  return MakePenaltyCost<VelocityConstraint, 3, 3, 1>(c, spec);
}

}  // namespace tebvs
