// A closed-loop scenario as read from a scenario file
// (../shared/spec/problem-format.md, "Scenario"; sim/scenario_json.h): a
// problem whose start is where the robot starts and whose goal is the final
// goal, an optional global path, the simulation options (in
// problem.config.simulation) and the planners to compare.
#ifndef TEBVS_SIM_SCENARIO_H_
#define TEBVS_SIM_SCENARIO_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tebvs/core/problem.h"

namespace tebvs {

// The planner names a scenario may list: "dwa", "teb", "teb_vs".
const std::vector<std::string>& KnownPlanners();

struct Scenario {
  std::string name;
  std::string description;
  std::string source;
  std::map<std::string, double> difficulty;  // metadata, carried into reports
  Problem problem;
  std::vector<Vec2> global_path;  // empty: aim at the goal
  int64_t seed = 1;               // of the first run; --seeds=N adds 0..N-1
  std::vector<std::string> planners = KnownPlanners();  // all of them
};

}  // namespace tebvs

#endif  // TEBVS_SIM_SCENARIO_H_
