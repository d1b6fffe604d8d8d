// tebvs: Timed-Elastic-Band trajectory optimization for mobile robots. Include
// this one header to use the library: load or build a Problem, hand it to a
// Planner, read the Result.
#ifndef TEBVS_TEBVS_H_
#define TEBVS_TEBVS_H_

#include "admm/admm.h"
#include "core/band.h"
#include "core/json_io.h"
#include "core/options.h"
#include "core/parameters.h"
#include "core/problem.h"
#include "core/result.h"
#include "core/status.h"
#include "core/trajectory.h"
#include "teb/planner.h"

#endif  // TEBVS_TEBVS_H_
