// A closed-loop scenario as read from a scenario file
// (docs/formats.md, "Scenario"): a problem whose start is
// where the robot starts and whose goal is the final goal, an optional global
// path, the simulation options (in problem.config.simulation) and the planners
// to compare.
#ifndef TEBVS_CORE_SCENARIO_H_
#define TEBVS_CORE_SCENARIO_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tebvs/core/problem.h"
#include "tebvs/core/status.h"

namespace tebvs {

struct Scenario {
  std::string name;
  std::string description;
  std::string source;
  std::map<std::string, double> difficulty;  // metadata, carried into reports
  Problem problem;
  std::vector<Vec2> global_path;  // empty: aim at the goal
  int64_t seed = 1;               // of the first run; --seeds=N adds 0..N-1
  std::vector<std::string> planners = {"dwa", "teb", "teb_vs"};
};

// The planner names a scenario may list.
const std::vector<std::string>& KnownPlanners();

// Parses a scenario from JSON text; `base_dir` resolves the problem's
// map.yaml. Messages: "<json path>: <what was expected>", paths from the
// scenario's root ("/problem/robot/max_vel_x", "/simulation/noise/v_std").
StatusOr<Scenario> ParseScenario(const std::string& text,
                                 const std::string& base_dir = ".");
// A validation message about a scenario's configuration with its JSON path
// from the scenario's root: "/robot/..." becomes "/problem/robot/...";
// "/simulation/..." and messages without a path stay.
std::string ScenarioMessage(const std::string& message);

// Reads and parses a scenario file: "<file>: <json path>: <what>".
StatusOr<Scenario> LoadScenarioFile(const std::string& path);

}  // namespace tebvs

#endif  // TEBVS_CORE_SCENARIO_H_
