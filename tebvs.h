// tebvs: Timed-Elastic-Band trajectory optimization for mobile robots. Include
// this one header to use the library: load or build a Problem, hand it to a
// Planner, read the Result; check a band against the collision scene, load
// maps, draw plans (docs/api.md: a live robot loop).
#ifndef TEBVS_TEBVS_H_
#define TEBVS_TEBVS_H_

#include "tebvs/admm/admm.h"
#include "tebvs/collision/association.h"
#include "tebvs/collision/occupancy_map.h"
#include "tebvs/collision/scene.h"
#include "tebvs/core/band.h"
#include "tebvs/core/footprint.h"
#include "tebvs/core/json_io.h"
#include "tebvs/core/options.h"
#include "tebvs/core/parameters.h"
#include "tebvs/core/problem.h"
#include "tebvs/core/result.h"
#include "tebvs/core/status.h"
#include "tebvs/core/trajectory.h"
#include "tebvs/core/validate.h"
#include "tebvs/homotopy/class_planner.h"
#include "tebvs/homotopy/signature.h"
#include "tebvs/sim/report.h"
#include "tebvs/teb/planner.h"
#include "tebvs/teb/recovery.h"

#endif  // TEBVS_TEBVS_H_
