#include "apps/simulate_command.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "apps/demo_scenario.h"
#include "apps/flags.h"
#include "collision/occupancy_map.h"
#include "core/file_io.h"
#include "core/problem_json.h"
#include "sim/report.h"
#include "sim/scenario_json.h"
#include "sim/simulator.h"

namespace tebvs::app {
namespace {

std::vector<std::string> SplitComma(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// The reports written beside the traces, each with its writer; report.md is
// also printed.
struct ReportFile {
  const char* name;
  std::string (*write)(const Scenario& scenario,
                       const std::vector<std::string>& planners,
                       const std::vector<RunResult>& runs);
};
const ReportFile kReportFiles[] = {
    {"report.json", ReportJson},
    {"report.md", ReportMarkdown},
    {"paths.svg", PathsSvg},
    {"velocities.svg",
     [](const Scenario& sc, const std::vector<std::string>& planners,
        const std::vector<RunResult>& runs) {
       return VelocitySvg(planners, runs, sc.problem.config.robot);
     }}};
constexpr const char* kPrintedReport = "report.md";

std::string TraceFileName(const std::string& planner, int64_t seed) {
  return "trace_" + planner + "_seed" + std::to_string(seed) + ".csv";
}

// Which cycles --dump_cycles names: all (empty), those without a usable plan
// ("failed"), or a list of 0-based indices.
struct DumpCycles {
  bool all = true;
  bool failed = false;
  std::vector<int> cycles;
  bool Wants(int cycle, bool plan_ok) const {
    if (all) return true;
    if (failed) return !plan_ok;
    return std::find(cycles.begin(), cycles.end(), cycle) != cycles.end();
  }
};

StatusOr<DumpCycles> ParseDumpCycles(const std::string& text) {
  DumpCycles d;
  if (text.empty()) return d;
  d.all = false;
  if (text == "failed") {
    d.failed = true;
    return d;
  }
  for (const std::string& item : SplitComma(text)) {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (end == item.c_str() || *end != '\0' || v < 0 || v > 100000000)
      return InvalidArgumentError(
          "--dump_cycles: expected 'failed' or cycle indices >= 0 separated "
          "by commas, got '" +
          ClipForMessage(item) + "'");
    d.cycles.push_back(static_cast<int>(v));
  }
  return d;
}

// --plot_cycles, --plot_candidates_cycles (`flag`): 0-based indices, at most
// kMaxPlotCycles of them.
constexpr size_t kMaxPlotCycles = 50;
StatusOr<std::vector<int>> ParsePlotCycles(const std::string& text,
                                           const std::string& flag) {
  std::vector<int> out;
  for (const std::string& item : SplitComma(text)) {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (end == item.c_str() || *end != '\0' || v < 0 || v > 100000000)
      return InvalidArgumentError(
          flag + ": expected cycle indices >= 0 separated by commas, got '" +
          ClipForMessage(item) + "'");
    if (std::find(out.begin(), out.end(), v) == out.end())
      out.push_back(static_cast<int>(v));
  }
  if (out.size() > kMaxPlotCycles)
    return InvalidArgumentError(flag + ": at most " +
                                std::to_string(kMaxPlotCycles) +
                                " cycles, got " + std::to_string(out.size()));
  if (!text.empty() && out.empty())
    return InvalidArgumentError(
        flag + ": expected cycle indices >= 0 separated by commas");
  return out;
}

std::string CandidatesFileName(const std::string& planner, int64_t seed,
                               int cycle) {
  return "candidates_" + planner + "_seed" + std::to_string(seed) + "_cycle" +
         std::to_string(cycle) + ".svg";
}

// The candidate bands of the cycle just planned as an SVG (empty: none).
std::string CandidatesPlot(const LocalPlanner& lp, int cycle, double t) {
  const Problem* p = lp.last_problem();
  const std::vector<CandidateBand>& cands = lp.last_candidates();
  if (p == nullptr || cands.empty()) return "";
  Result r;
  r.method = p->method;
  r.candidates = cands;
  for (const CandidateBand& c : cands)
    if (c.chosen) {
      r.trajectory = c.trajectory;
      r.status = c.status;
    }
  char title[160];
  std::snprintf(title, sizeof title,
                "%s, cycle %d (t = %.2f s): %zu candidate bands", lp.name(),
                cycle, t, cands.size());
  return CandidatesSvg(*p, r, title);
}

std::string DumpFileName(const std::string& planner, int64_t seed, int cycle) {
  return planner + "_seed" + std::to_string(seed) + "_cycle" +
         std::to_string(cycle) + ".json";
}

// One run; with a dump folder, the problems of the chosen cycles as {file
// name, JSON} (DWA plans no problem).
// The first seed's run keeps the snapshots of `plot_cycles` (paths.svg) and
// plots the candidates of `candidate_cycles` ({file name, SVG} in `plots`).
StatusOr<RunResult> RunOne(
    const Scenario& scenario, const std::string& planner, int64_t seed,
    const DumpCycles* dump, const std::vector<int>& plot_cycles,
    const std::vector<int>& candidate_cycles,
    std::vector<std::pair<std::string, std::string>>* dumped,
    std::vector<std::pair<std::string, std::string>>* plots) {
  StatusOr<std::unique_ptr<LocalPlanner>> made =
      MakeLocalPlanner(planner, scenario.problem);
  if (!made.ok()) return made.status();
  LocalPlanner* lp = made->get();
  SimulateOptions options;
  const bool first = seed == scenario.seed;
  if (first) options.snapshot_cycles = plot_cycles;
  int cycle = 0;
  if (dump != nullptr || (first && !candidate_cycles.empty())) {
    options.on_cycle = [&](const TraceSample& s) {
      const Problem* p = lp->last_problem();
      if (dump != nullptr && p != nullptr && dump->Wants(cycle, s.plan_ok))
        dumped->push_back(
            {DumpFileName(planner, seed, cycle), ProblemToJson(*p) + "\n"});
      if (first && std::find(candidate_cycles.begin(), candidate_cycles.end(),
                             cycle) != candidate_cycles.end()) {
        std::string svg = CandidatesPlot(*lp, cycle, s.t);
        if (!svg.empty())
          plots->push_back(
              {CandidatesFileName(planner, seed, cycle), std::move(svg)});
      }
      ++cycle;
    };
  }
  return Simulate(scenario, lp, seed, options);
}

}  // namespace

int RunSimulate(const std::vector<std::string>& inputs) {
  if (inputs.size() > 1)
    return Usage("simulate takes at most one SCENARIO.json");
  const bool demo = inputs.empty();
  const std::string source = demo ? kDemoScenarioName : inputs[0];
  // The teb_local_planner YAML (--ros_params or the scenario's ros_params) is
  // an input too.
  std::vector<std::string> warnings;
  std::vector<std::string> read_files;
  const RosParamsOptions ros = RosParamsFlags(&warnings, &read_files);
  StatusOr<Scenario> loaded = demo ? ParseScenario(kDemoScenario, ".", ros)
                                   : LoadScenarioFile(source, ros);
  if (!loaded.ok()) {
    const std::string& m = loaded.status().message();
    const bool own = !demo || m.rfind(ros.file + ": ", 0) == 0;
    return Usage(own ? m : source + ": " + m);
  }
  PrintWarnings(warnings);
  Scenario scenario = std::move(loaded).value();
  // The map file is read here, not inside the runs.
  if (!demo) read_files.push_back(source);
  if (Status s = LoadMapFiles(&scenario.problem, &read_files); !s.ok())
    return Usage(source + ": " + s.message());
  if (FlagWasSet("method"))
    return Usage(
        "--method: tebvs simulate runs the planners of --planners (or the "
        "scenario's list)");
  if (Status s = ApplyParameterFlags(&scenario.problem); !s.ok()) {
    return Usage(s.message().rfind("--", 0) == 0
                     ? s.message()
                     : source + ": " + ScenarioMessage(s.message()));
  }
  std::vector<std::string> planners = scenario.planners;
  if (FlagWasSet("planners")) {
    planners = SplitComma(FlagString("planners"));
    if (planners.empty())
      return Usage("--planners: expected a list of dwa, teb, teb_vs");
    for (size_t i = 0; i < planners.size(); ++i) {
      const auto& known = KnownPlanners();
      if (std::find(known.begin(), known.end(), planners[i]) == known.end())
        return Usage("--planners: expected dwa, teb or teb_vs, got '" +
                     ClipForMessage(planners[i]) + "'");
      if (std::find(planners.begin(), planners.begin() + i, planners[i]) !=
          planners.begin() + i)
        return Usage("--planners: '" + planners[i] + "' listed twice");
    }
  }
  const int seeds = std::stoi(FlagString("seeds"));
  if (seeds < 1 || seeds > 100000)
    return Usage("--seeds: expected 1 to 100000, got " + std::to_string(seeds));
  const StatusOr<int> threads =
      ThreadCount(planners.size() * static_cast<size_t>(seeds), 1);
  std::error_code ec;
  if (!threads.ok()) return Usage(threads.status().message());
  const std::string out_dir = FlagString("out_dir");
  if (out_dir.empty()) return Usage("simulate needs --out_dir DIR");
  const std::string dump_dir = FlagString("dump_problems");
  const StatusOr<DumpCycles> dump_cycles =
      ParseDumpCycles(FlagString("dump_cycles"));
  if (!dump_cycles.ok()) return Usage(dump_cycles.status().message());
  const StatusOr<std::vector<int>> plot_cycles =
      ParsePlotCycles(FlagString("plot_cycles"), "--plot_cycles");
  if (!plot_cycles.ok()) return Usage(plot_cycles.status().message());
  const StatusOr<std::vector<int>> candidate_cycles = ParsePlotCycles(
      FlagString("plot_candidates_cycles"), "--plot_candidates_cycles");
  if (!candidate_cycles.ok()) return Usage(candidate_cycles.status().message());
  if (!candidate_cycles->empty() &&
      !scenario.problem.config.homotopy.enable_homotopy_class_planning)
    return Usage(
        "--plot_candidates_cycles: needs homotopy.enable_homotopy_class_"
        "planning (--enable_homotopy_class_planning=true): one band has no "
        "candidates");
  if (FlagWasSet("dump_cycles") && dump_dir.empty())
    return Usage("--dump_cycles needs --dump_problems DIR");
  if (!dump_dir.empty() && std::filesystem::exists(dump_dir, ec) &&
      !std::filesystem::is_directory(dump_dir, ec))
    return Usage("--dump_problems: " + dump_dir +
                 ": exists and is not a directory");
  const bool dir_existed = std::filesystem::exists(out_dir, ec);
  if (dir_existed && !std::filesystem::is_directory(out_dir, ec))
    return Usage("--out_dir: " + out_dir + ": exists and is not a directory");

  // The files it will write, checked before any run (not a directory, not an
  // input).
  std::vector<std::string> names;
  for (const ReportFile& f : kReportFiles) names.push_back(f.name);
  for (const std::string& p : planners) {
    for (int k = 0; k < seeds; ++k)
      names.push_back(TraceFileName(p, scenario.seed + k));
    for (int c : *candidate_cycles)
      names.push_back(CandidatesFileName(p, scenario.seed, c));
  }
  if (dir_existed) {
    for (const std::string& name : names) {
      const std::string path = (std::filesystem::path(out_dir) / name).string();
      if (Status s = CheckOutputPath(path, read_files).status(); !s.ok())
        return OutputError("--out_dir", s);
    }
  }

  // Check the planners on the first cycle's input before anything is written.
  for (const std::string& p : planners) {
    StatusOr<std::unique_ptr<LocalPlanner>> made =
        MakeLocalPlanner(p, scenario.problem);
    if (!made.ok()) return Usage(source + ": " + made.status().message());
  }

  // Jobs: planner-major, seeds in order; results land in their slot, so the
  // report does not depend on --threads.
  struct Job {
    std::string planner;
    int64_t seed;
  };
  std::vector<Job> jobs;
  for (const std::string& p : planners) {
    for (int k = 0; k < seeds; ++k) jobs.push_back({p, scenario.seed + k});
  }
  std::vector<StatusOr<RunResult>> results(
      jobs.size(), StatusOr<RunResult>(InternalError("not run")));
  std::vector<std::vector<std::pair<std::string, std::string>>> dumped(
      jobs.size()),
      plots(jobs.size());
  const DumpCycles* dump = dump_dir.empty() ? nullptr : &*dump_cycles;
  std::atomic<size_t> next{0};
  std::mutex progress_mutex;
  size_t done = 0;
  const bool tty = isatty(fileno(stderr));
  auto worker = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      results[i] =
          RunOne(scenario, jobs[i].planner, jobs[i].seed, dump, *plot_cycles,
                 *candidate_cycles, &dumped[i], &plots[i]);
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      std::string line = "simulate: " + std::to_string(done) + "/" +
                         std::to_string(jobs.size()) + " " + jobs[i].planner +
                         " seed " + std::to_string(jobs[i].seed);
      if (results[i].ok()) {
        const RunMetrics& m = results[i]->metrics;
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      ": %s at %.1f s, end error %.3f m, %.2f ms/cycle",
                      OutcomeName(m.outcome), m.time, m.end_position_error,
                      m.plan_ms.mean);
        line += buf;
      }
      if (tty) {
        std::fprintf(stderr, "\r%-100s", line.c_str());
        if (done == jobs.size()) std::fprintf(stderr, "\n");
      } else {
        std::fprintf(stderr, "%s\n", line.c_str());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < *threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();

  std::vector<RunResult> runs;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!results[i].ok()) {
      const Status& s = results[i].status();
      if (s.code() == StatusCode::kInvalidArgument)
        return Usage(source + ": " + s.message());
      std::cerr << "tebvs: " << source << ": " << jobs[i].planner << ": "
                << s.message() << "\n";
      return kExitFailure;
    }
    runs.push_back(std::move(results[i]).value());
  }
  const std::filesystem::path dir(out_dir);
  std::vector<std::pair<std::string, std::string>> files;
  std::string printed;
  for (const ReportFile& f : kReportFiles) {
    files.push_back({f.name, f.write(scenario, planners, runs)});
    if (files.back().first == kPrintedReport) printed = files.back().second;
  }
  for (const RunResult& r : runs)
    files.push_back({TraceFileName(r.planner, r.seed), TraceCsv(r)});
  for (auto& run_plots : plots)
    for (auto& plot : run_plots) files.push_back(std::move(plot));
  // The dumped problems go to their own folder, with the rest or not at all.
  std::vector<std::pair<std::string, std::string>> dump_files;
  for (auto& run_dumps : dumped) {
    for (auto& [name, json] : run_dumps)
      dump_files.push_back(
          {(std::filesystem::path(dump_dir) / name).string(), std::move(json)});
  }
  if (!dump_dir.empty()) std::filesystem::create_directories(dump_dir, ec);
  if (ec) {
    std::cerr << "tebvs: " << dump_dir
              << ": cannot create directory: " << ec.message() << "\n";
    return kExitFailure;
  }
  // Every file or none: the folder is made now (and removed again if this
  // command made it and a file cannot be written).
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << "tebvs: " << out_dir
              << ": cannot create directory: " << ec.message() << "\n";
    return kExitFailure;
  }
  Status written = Status::Ok();
  {
    OutputSet set;
    for (const auto& [name, contents] : files) {
      written = set.Add((dir / name).string(), contents);
      if (!written.ok()) break;
    }
    for (const auto& [path, contents] : dump_files) {
      if (!written.ok()) break;
      written = set.Add(path, contents);
    }
    if (written.ok()) written = set.Commit();
  }
  if (!written.ok()) {
    if (!dir_existed) std::filesystem::remove(out_dir, ec);  // empty: rmdir
    std::cerr << "tebvs: " << written.message() << "\n";
    return kExitFailure;
  }
  std::cout << printed;
  std::cout.flush();
  std::cerr << "simulate: wrote " << files.size() << " files to " << out_dir
            << "\n";
  if (!dump_dir.empty())
    std::cerr << "simulate: wrote " << dump_files.size() << " problems to "
              << dump_dir << "\n";
  return kExitOk;
}

}  // namespace tebvs::app
