// Autodiff instantiation of the omni velocity term.
#include "costs/omni_velocity.h"

#include "costs/constraint_forms.h"

namespace tebvs {

ceres::CostFunction* CreateOmniVelocityPenalty(const OmniVelocityConstraint& c,
                                               const PenaltySpec<7>& spec) {
  return MakePenaltyCost<OmniVelocityConstraint, 3, 3, 1>(c, spec);
}

}  // namespace tebvs
