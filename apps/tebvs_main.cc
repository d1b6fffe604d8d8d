// The tebvs program: `tebvs solve [PROBLEM.json] [--out FILE] [--svg FILE]
// [--method=...] [--PARAM=...]`, `tebvs simulate [SCENARIO.json] --out_dir DIR`
// (apps/simulate_command.h), `tebvs sweep`, `tebvs sweep-summary`,
// `tebvs params`, `tebvs bench` (apps/bench_command.h). Exit codes
// (../shared/spec/problem-format.md): 0 a result was written, 2 invalid input
// or usage (one line on stderr naming the file, the JSON path and what was
// expected), 1 other.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "admm/admm.h"
#include "apps/bench_command.h"
#include "apps/demo_problem.h"
#include "apps/flags.h"
#include "apps/simulate_command.h"
#include "apps/sweep_command.h"
#include "collision/occupancy_map.h"
#include "core/file_io.h"
#include "core/problem_json.h"
#include "core/result_json.h"
#include "homotopy/class_planner.h"
#include "sim/report.h"

namespace tebvs::app {
namespace {

int Solve(const ParsedArgs& args) {
  if (args.positional.size() > 2)
    return Usage("solve takes at most one PROBLEM.json");
  const bool demo = args.positional.size() < 2;
  const std::string source = demo ? kDemoProblemName : args.positional[1];
  // The teb_local_planner YAML (--ros_params or the file's ros_params) is an
  // input too.
  std::vector<std::string> warnings;
  std::vector<std::string> inputs;
  const RosParamsOptions ros = RosParamsFlags(&warnings, &inputs);
  StatusOr<Problem> loaded = demo ? ParseProblem(kDemoProblem, ".", ros)
                                  : LoadProblemFile(source, ros);
  if (!loaded.ok()) {
    const std::string& m = loaded.status().message();
    // The flag's file names itself.
    const bool own = !demo || m.rfind(ros.file + ": ", 0) == 0;
    return Usage(own ? m : source + ": " + m);
  }
  PrintWarnings(warnings);
  Problem problem = std::move(loaded).value();
  // The map file is read here, not inside the plan.
  if (!demo) inputs.push_back(source);
  if (Status s = LoadMapFiles(&problem, &inputs); !s.ok())
    return Usage(source + ": " + s.message());
  if (Status s = ApplyParameterFlags(&problem); !s.ok()) {
    // Cross-field rules name the JSON path; say which file the other value came
    // from.
    return Usage(s.message().rfind("--", 0) == 0 ? s.message()
                                                 : source + ": " + s.message());
  }
  // The outputs are checked before any work: not a directory, not the input.
  const std::string out = FlagString("out");
  const std::string svg = FlagString("svg");
  const std::string admm_svg = FlagString("admm_svg");
  for (const auto& [flag, path] :
       {std::pair{"--out", out}, std::pair{"--svg", svg},
        std::pair{"--admm_svg", admm_svg}}) {
    if (path.empty()) continue;
    if (StatusOr<OutputKind> k = CheckOutputPath(path, inputs); !k.ok())
      return OutputError(flag, k.status());
  }
  const std::vector<std::string> outputs = {out, svg, admm_svg};
  for (size_t a = 0; a < outputs.size(); ++a) {
    for (size_t b = a + 1; b < outputs.size(); ++b) {
      if (!outputs[a].empty() && !outputs[b].empty() &&
          SameOutputFile(outputs[a], outputs[b]))
        return Usage("--out, --svg and --admm_svg name the same file: " +
                     outputs[b]);
    }
  }
  // One band, or one per homotopy class with
  // homotopy.enable_homotopy_class_planning (homotopy/class_planner.h).
  ClassPlanner planner;
  StatusOr<Result> result = planner.Plan(problem);
  if (!result.ok()) {
    if (result.status().code() == StatusCode::kInvalidArgument ||
        result.status().code() == StatusCode::kNotFound) {
      return Usage(source + ": " + result.status().message());
    }
    std::cerr << "tebvs: " << source << ": " << result.status().message()
              << "\n";
    return kExitFailure;
  }
  const std::string json = ResultToJson(*result);
  // Both files or neither.
  OutputSet files;
  Status written = Status::Ok();
  if (!out.empty()) written = files.Add(out, json);
  if (written.ok() && !svg.empty())
    written = files.Add(svg, SolutionSvg(problem, *result));
  if (written.ok() && !admm_svg.empty())
    written = files.Add(admm_svg, AdmmHistorySvg(*result, problem.config.admm));
  if (written.ok()) written = files.Commit();
  if (!written.ok()) {
    std::cerr << "tebvs: " << written.message() << "\n";
    return kExitFailure;
  }
  if (out.empty()) {
    std::cout << json;
    std::cout.flush();
    if (!std::cout) {
      std::cerr << "tebvs: cannot write to stdout\n";
      return kExitFailure;
    }
  }
  const Result& r = *result;
  std::fprintf(
      stderr,
      "tebvs: %s: %s, %d poses, duration %.2f s, solve %.2f ms, command v=%.3f "
      "omega=%.3f, worst excess: velocity %.3g m/s, acceleration %.3g m/s^2\n",
      source.c_str(), PlanStatusName(r.status), r.stats.poses, r.duration,
      r.stats.solve_time_ms, r.command.v, r.command.omega,
      r.violations.velocity, r.violations.acceleration);
  for (const std::string& w : r.warnings)
    std::cerr << "tebvs: warning: " << w << "\n";
  return kExitOk;
}

int Main(int argc, char** argv) {
  // A reader that goes away (`tebvs solve | head`, a FIFO) is a write error
  // (exit 1), not a signal.
  std::signal(SIGPIPE, SIG_IGN);
  RegisterParameterFlags();
  StatusOr<ParsedArgs> args = ParseArgs(argc, argv);
  if (!args.ok()) return Usage(args.status().message());
  const std::string command =
      args->positional.empty() ? "" : args->positional[0];
  if (args->help) {
    std::cout << HelpText(command);
    return kExitOk;
  }
  if (command.empty())
    return Usage("missing command (try: tebvs solve, tebvs --help)");
  if (command == "solve") return Solve(*args);
  if (command == "sweep" || command == "sweep-summary") {
    const std::vector<std::string> inputs(args->positional.begin() + 1,
                                          args->positional.end());
    return command == "sweep" ? RunSweep(inputs) : RunSweepSummary(inputs);
  }
  if (command == "bench") {
    return RunBench(std::vector<std::string>(args->positional.begin() + 1,
                                             args->positional.end()));
  }
  if (command == "simulate") {
    return RunSimulate(std::vector<std::string>(args->positional.begin() + 1,
                                                args->positional.end()));
  }
  if (command == "params") {
    if (args->positional.size() > 1)
      return Usage(
          "params takes no arguments besides --json and --teb_local_planner");
    const bool json = FlagWasSet("json") && FlagString("json") == "true";
    std::cout << (FlagString("teb_local_planner") == "true"
                      ? TebMappingText(json)
                      : ParamsText(json));
    return kExitOk;
  }
  return Usage("unknown command '" + command + "' (try: tebvs --help)");
}

}  // namespace
}  // namespace tebvs::app

int main(int argc, char** argv) { return tebvs::app::Main(argc, argv); }
