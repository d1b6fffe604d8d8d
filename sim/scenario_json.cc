// The scenario reader (see sim/scenario_json.h), on the field readers of
// core/json_fields.h: errors inside are thrown as JsonError and become a
// Status at the entry points.
#include "sim/scenario_json.h"

#include <cmath>
#include <optional>

#include "core/json_fields.h"
#include "core/ros_params.h"
#include "core/validate.h"

namespace tebvs {
namespace {

using json_fields::CheckKeys;
using json_fields::Describe;
using json_fields::Fail;
using json_fields::json;
using json_fields::JsonError;
using json_fields::Number;
using json_fields::Object;
using json_fields::Points;
using json_fields::ReadProblem;
using json_fields::ReadSection;
using json_fields::Require;
using json_fields::String;

// A scenario: ReadProblem's paths get the "/problem" prefix.
Scenario ReadScenario(const json& doc, const std::string& base_dir,
                      RosParamsContext* ros) {
  // defaults < the parameter file < the scenario's fields.
  const json root = ApplyRosParams(doc, base_dir, true, ros);
  CheckKeys(root, "",
            {"name", "description", "source", "difficulty", "problem",
             "global_path", "simulation", "planners"});
  Scenario sc;
  if (auto it = root.find("name"); it != root.end())
    sc.name = String(*it, "/name");
  if (auto it = root.find("description"); it != root.end())
    sc.description = String(*it, "/description");
  if (auto it = root.find("source"); it != root.end())
    sc.source = String(*it, "/source");
  if (auto it = root.find("difficulty"); it != root.end()) {
    Object(*it, "/difficulty");
    for (auto d = it->begin(); d != it->end(); ++d)
      sc.difficulty[d.key()] = Number(*d, "/difficulty/" + d.key());
  }
  try {
    sc.problem = ReadProblem(Require(root, "problem", ""), base_dir);
  } catch (const JsonError& e) {
    throw JsonError{"/problem" + (e.path == "/" ? "" : e.path), e.what};
  }
  if (auto it = root.find("global_path"); it != root.end())
    sc.global_path = Points(*it, "/global_path", 2, "points");
  if (auto it = root.find("simulation"); it != root.end()) {
    ReadSection(*it, "simulation", "/simulation",
                {"seed", "noise", "perception"}, &sc.problem.config);
    if (auto s = it->find("seed"); s != it->end()) {
      const double seed = Number(*s, "/simulation/seed");
      if (seed != std::floor(seed) || seed < 0 || seed > 9.0e15)
        Fail("/simulation/seed",
             "expected a whole number >= 0, got " + Describe(*s));
      sc.seed = static_cast<int64_t>(seed);
    }
    if (auto n = it->find("noise"); n != it->end())
      ReadSection(*n, "noise", "/simulation/noise", {}, &sc.problem.config);
    if (auto n = it->find("perception"); n != it->end())
      ReadSection(*n, "perception", "/simulation/perception", {},
                  &sc.problem.config);
  }
  if (auto it = root.find("planners"); it != root.end()) {
    if (!it->is_array() || it->empty())
      Fail("/planners",
           "expected a non-empty array of planner names, got " + Describe(*it));
    sc.planners.clear();
    for (size_t i = 0; i < it->size(); ++i) {
      const std::string p = "/planners/" + std::to_string(i);
      const std::string name = String((*it)[i], p);
      bool known = false;
      for (const std::string& k : KnownPlanners()) known = known || name == k;
      if (!known)
        Fail(p, "expected \"dwa\", \"teb\" or \"teb_vs\", got " +
                    Describe((*it)[i]));
      for (const std::string& q : sc.planners) {
        if (q == name) Fail(p, "planner \"" + name + "\" listed twice");
      }
      sc.planners.push_back(name);
    }
  }
  return sc;
}

}  // namespace

namespace {

StatusOr<Scenario> Parse(const std::string& text, const std::string& base_dir,
                         const RosParamsOptions& options,
                         const RosParamsOverlay* flag) {
  RosParamsOverlay used;
  RosParamsContext ctx{flag, options.strict, &used};
  StatusOr<Scenario> scenario = json_fields::ParseDocument<Scenario>(
      text, "scenario",
      [&](const json& root) { return ReadScenario(root, base_dir, &ctx); });
  if (scenario.ok()) {
    Status s = ValidateProblem(scenario->problem);
    if (!s.ok()) s = Status(s.code(), ScenarioMessage(s.message()));
    if (s.ok()) s = ValidatePath(scenario->global_path, "/global_path");
    if (!s.ok()) scenario = s;
  }
  if (!scenario.ok() && ctx.applied) {
    // A bad value that came from the parameter file says so (its problem
    // paths sit under /problem, the simulation's at the root).
    std::string m =
        WithRosOrigin(scenario.status().message(), used, "/problem");
    if (m == scenario.status().message()) m = WithRosOrigin(m, used);
    return Status(scenario.status().code(), m);
  }
  if (scenario.ok()) ReportRosParams(ctx, options);
  return scenario;
}

}  // namespace

StatusOr<Scenario> ParseScenario(const std::string& text,
                                 const std::string& base_dir) {
  return ParseScenario(text, base_dir, RosParamsOptions());
}

StatusOr<Scenario> ParseScenario(const std::string& text,
                                 const std::string& base_dir,
                                 const RosParamsOptions& ros) {
  std::optional<RosParamsOverlay> flag;
  if (Status s = LoadRosParamsFlagFile(ros, &flag); !s.ok()) return s;
  return Parse(text, base_dir, ros, flag ? &*flag : nullptr);
}

StatusOr<Scenario> LoadScenarioFile(const std::string& path,
                                    const RosParamsOptions& ros) {
  std::optional<RosParamsOverlay> flag;
  if (Status s = LoadRosParamsFlagFile(ros, &flag); !s.ok()) return s;
  return json_fields::LoadFile<Scenario>(
      path, [&](const std::string& text, const std::string& dir) {
        return Parse(text, dir, ros, flag ? &*flag : nullptr);
      });
}

std::string ScenarioMessage(const std::string& m) {
  // The simulation section sits at the scenario's root, the rest in its
  // problem.
  if (m.empty() || m[0] != '/' || m.rfind("/simulation", 0) == 0) return m;
  return "/problem" + m;
}

StatusOr<Scenario> LoadScenarioFile(const std::string& path) {
  return LoadScenarioFile(path, RosParamsOptions());
}

}  // namespace tebvs
