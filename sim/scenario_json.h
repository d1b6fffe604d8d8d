// Reading scenario files (../shared/spec/problem-format.md, "Scenario"): the
// problem is read as core/problem_json.h reads one, with its JSON paths under
// "/problem"; the simulation section and the planners are the simulation's.
#ifndef TEBVS_SIM_SCENARIO_JSON_H_
#define TEBVS_SIM_SCENARIO_JSON_H_

#include <string>

#include "tebvs/core/problem_json.h"
#include "tebvs/core/status.h"
#include "tebvs/sim/scenario.h"

namespace tebvs {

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

// The same with a teb_local_planner parameter file (core/problem_json.h,
// RosParamsOptions): the scenario's "ros_params" at its root (relative to its
// folder) or `ros.file`, applied to its problem and its simulation section
// (goal tolerances, look-ahead) before their own fields.
StatusOr<Scenario> ParseScenario(const std::string& text,
                                 const std::string& base_dir,
                                 const RosParamsOptions& ros);
StatusOr<Scenario> LoadScenarioFile(const std::string& path,
                                    const RosParamsOptions& ros);

}  // namespace tebvs

#endif  // TEBVS_SIM_SCENARIO_JSON_H_
