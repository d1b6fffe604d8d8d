// Autodiff instantiation of the rotation-direction preference.
#include "costs/prefer_rotdir.h"

#include "costs/constraint_forms.h"

namespace tebvs {

ceres::CostFunction* CreatePreferRotDirPenalty(const PreferRotDirConstraint& c,
                                               const PenaltySpec<1>& spec) {
  return MakePenaltyCost<PreferRotDirConstraint, 3, 3>(c, spec);
}

}  // namespace tebvs
