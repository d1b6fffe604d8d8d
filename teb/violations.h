// The largest excess of each limit on a band, from the constraint functors of
// the term table (teb/terms.cc) called with doubles: the same g(x) the
// optimization sees. Clearance is not among them: the planner reports it from
// the exact check of the whole band (CheckBand), between poses too.
#ifndef TEBVS_TEB_VIOLATIONS_H_
#define TEBVS_TEB_VIOLATIONS_H_

#include "tebvs/core/band.h"
#include "tebvs/core/problem.h"
#include "tebvs/core/result.h"

namespace tebvs {

Violations ComputeViolations(const Band& band, const Problem& problem);

}  // namespace tebvs

#endif  // TEBVS_TEB_VIOLATIONS_H_
