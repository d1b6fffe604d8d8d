// libFuzzer target: the problem and scenario JSON loaders (parse, then
// validate), as `tebvs solve` and `tebvs simulate` read a file: every input
// goes through both. Any input must give a Problem / Scenario or a Status,
// never a crash, a leak or undefined behaviour. Map files the input names are
// resolved against a folder that does not exist.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/json_io.h"
#include "sim/scenario_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tebvs::StatusOr<tebvs::Problem> p =
      tebvs::ParseProblem(text, "/nonexistent-tebvs-fuzz");
  if (p.ok()) {
    // Touch what was parsed, so the loader's work is not optimized away.
    volatile size_t n = p->obstacles.size() + p->via_points.size();
    (void)n;
  }
  tebvs::StatusOr<tebvs::Scenario> sc =
      tebvs::ParseScenario(text, "/nonexistent-tebvs-fuzz");
  if (sc.ok()) {
    volatile size_t n = sc->global_path.size() + sc->planners.size() +
                        sc->problem.obstacles.size();
    (void)n;
  }
  return 0;
}
