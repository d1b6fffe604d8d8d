// Autodiff instantiation of the turning-radius term.
#include "costs/turning_radius.h"

#include "costs/constraint_forms.h"

namespace tebvs {

ceres::CostFunction* CreateTurningRadiusPenalty(
    const TurningRadiusConstraint& c, const PenaltySpec<1>& spec) {
  return MakePenaltyCost<TurningRadiusConstraint, 3, 3>(c, spec);
}

}  // namespace tebvs
