// libFuzzer target: the scenario loader (`tebvs simulate SCENARIO.json`,
// `tebvs sweep` over scenarios): ParseScenario on the whole input, which parses
// the JSON strictly, reads the problem, simulation, global path, seed and
// planners, and validates the configuration. Any input must give a Scenario or
// a Status, never a crash, a leak or undefined behaviour. Map files the input
// names are resolved against a folder that does not exist. A scenario that
// parses is also checked for what the loader promises: a planner list of known
// names (at least one, none twice), a seed >= 0, a global path of 0 or at
// least 2 points; otherwise the target traps so that the fuzzer reports it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scenario_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tebvs::StatusOr<tebvs::Scenario> sc =
      tebvs::ParseScenario(text, "/nonexistent-tebvs-fuzz");
  if (!sc.ok()) {
    // Every refusal says why.
    if (sc.status().message().empty()) __builtin_trap();
    return 0;
  }
  const auto& known = tebvs::KnownPlanners();
  const auto& planners = sc->planners;
  if (planners.empty()) __builtin_trap();
  for (auto p = planners.begin(); p != planners.end(); ++p) {
    if (std::find(known.begin(), known.end(), *p) == known.end())
      __builtin_trap();
    if (std::find(planners.begin(), p, *p) != p) __builtin_trap();
  }
  if (sc->seed < 0) __builtin_trap();
  if (sc->global_path.size() == 1) __builtin_trap();
  // Touch what was parsed, so the loader's work is not optimized away.
  volatile size_t n = sc->global_path.size() + sc->planners.size() +
                      sc->problem.obstacles.size() +
                      sc->problem.via_points.size() + sc->difficulty.size();
  (void)n;
  return 0;
}
