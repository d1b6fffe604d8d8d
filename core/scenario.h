// Moved: the Scenario type is in sim/scenario.h, its reader in
// sim/scenario_json.h (a scenario is the simulation's input). This header
// includes both so that code written before the move still compiles; nothing
// in core/ includes it (core/ does not depend on sim/).
#ifndef TEBVS_CORE_SCENARIO_H_
#define TEBVS_CORE_SCENARIO_H_

#include "tebvs/sim/scenario.h"
#include "tebvs/sim/scenario_json.h"

#endif  // TEBVS_CORE_SCENARIO_H_
