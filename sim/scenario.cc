// The simulation's planner names (see sim/scenario.h).
#include "sim/scenario.h"

namespace tebvs {

const std::vector<std::string>& KnownPlanners() {
  static const std::vector<std::string> kPlanners = {"dwa", "teb", "teb_vs"};
  return kPlanners;
}

}  // namespace tebvs
