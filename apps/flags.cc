// Registry-driven gflags flags, argument parsing and help.
#include "apps/flags.h"

#include <gflags/gflags.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/file_io.h"
#include "core/parameters.h"
#include "core/ros_params.h"

DEFINE_string(out, "", "Write the result JSON to this file instead of stdout");
DEFINE_bool(json, false, "tebvs params: print the parameters as JSON");
DEFINE_bool(teb_local_planner, false,
            "tebvs params: print the teb_local_planner mapping table");
// teb_local_planner parameter files (docs/formats.md, "ROS parameter files").
DEFINE_string(ros_params, "",
              "solve, simulate, sweep, bench: read this teb_local_planner YAML "
              "before the JSON fields (instead of the file's ros_params)");
DEFINE_bool(strict, false,
            "solve, simulate, sweep, bench: keys of the ros_params file that "
            "are not "
            "applied are an error (exit 2), not a warning");
// tebvs sweep / sweep-summary (docs/sweeps.md).
DEFINE_string(grid, "",
              "sweep: the parameter space, name=v1,v2;name=start:step:end");
DEFINE_int32(random, 0,
             "sweep: this many seeded random samples of the --grid ranges");
DEFINE_int64(seed, 1, "sweep: seed of --random");
DEFINE_string(methods, "teb,teb_vs",
              "sweep: methods to run, teb and/or teb_vs (scenarios: also dwa; "
              "default dwa,teb,teb_vs)");
DEFINE_int32(threads, 0,
             "sweep: worker threads, 0: all cores; simulate: runs in "
             "parallel (default 1, 0: all cores)");
DEFINE_string(shard, "", "sweep: run only part i of n (i/n, 0 <= i < n)");
DEFINE_string(by, "", "sweep-summary: group rows by these parameters");
DEFINE_string(metric, "solve_time_ms",
              "sweep-summary: the objectives, name[:min|max][,...]; the first "
              "picks the best setting and is plotted");
DEFINE_string(baseline, "",
              "sweep-summary: divide each row's objectives by those of its "
              "problem at this setting, name=value[;name=value]");
DEFINE_string(admm_svg, "",
              "solve: draw the ADMM history (residuals, tolerances, rho) "
              "here");
DEFINE_string(svg, "",
              "solve: draw the solution here; sweep-summary: write the plot "
              "of --metric here");
// tebvs simulate (docs/simulation.md).
DEFINE_string(out_dir, "",
              "simulate: write report.json, report.md, traces and plots here");
DEFINE_string(planners, "",
              "simulate: planners to run, of dwa,teb,teb_vs (default: the "
              "scenario's list)");
DEFINE_int32(seeds, 1,
             "simulate, sweep over scenarios: runs per planner, seeds seed .. "
             "seed + N - 1");
DEFINE_string(dump_problems, "",
              "simulate: write the exact problem of TEB and TEB-VS cycles "
              "here as problem JSON (replay one with tebvs solve)");
// tebvs bench (docs/formats.md, "tebvs bench").
DEFINE_int32(reps, 100, "bench: timed plans per problem and stage");
DEFINE_int32(warm, 10,
             "bench: calls of one planner per warm plan, the last timed (0: "
             "cold only)");
DEFINE_string(dump_cycles, "",
              "simulate: with --dump_problems, the cycles to write: "
              "0-based indices (e.g. 0,41) or 'failed'; default: all");
DEFINE_string(plot_candidates_cycles, "",
              "simulate: with enable_homotopy_class_planning, draw every "
              "candidate band of TEB and TEB-VS at these 0-based cycles of "
              "the first seed (e.g. 10,50), one SVG per planner and cycle");
DEFINE_string(plot_cycles, "",
              "simulate: draw what each planner's first seed saw at these "
              "0-based cycles (e.g. 10,50) in paths.svg: the laser scan, the "
              "costmap's lethal cells, its obstacle list");

namespace tebvs::app {
namespace {

// Flag storage lives as long as the program (gflags keeps pointers to it).
struct FlagStorage {
  std::deque<double> doubles;
  std::deque<gflags::int32> ints;
  std::deque<bool> bools;
  std::deque<std::string> strings;
};

FlagStorage& Storage() {
  static FlagStorage storage;
  return storage;
}

// The name options' flags: strings, a list comma-separated.
void RegisterChoiceFlags(FlagStorage* s) {
  const Problem defaults;
  for (const ChoiceInfo& c : Choices()) {
    if (!c.has_flag) continue;
    std::string d;
    for (const std::string& n : c.get(defaults))
      d += (d.empty() ? "" : ",") + n;
    s->strings.push_back(d);
    s->strings.push_back(d);
    std::string* cur = &s->strings[s->strings.size() - 2];
    std::string* def = &s->strings.back();
    gflags::FlagRegisterer reg(c.name, c.doc, "tebvs", cur, def);
  }
}

// The names of a flag's value: one, or for a list the comma-separated items
// (none for an empty value).
std::vector<std::string> FlagNames(const ChoiceInfo& c,
                                   const std::string& text) {
  if (c.kind == ChoiceKind::kOne) return {text};
  std::vector<std::string> names;
  if (text.empty()) return names;
  std::string cur;
  for (char ch : text + ",") {
    if (ch != ',') {
      if (ch != ' ') cur += ch;
      continue;
    }
    names.push_back(cur);
    cur.clear();
  }
  return names;
}

// Sets the name option `c` from its flag's text: "--kinematics: expected one
// of diff_drive, car_like, omni, got 'tank'".
Status ApplyChoiceFlag(const ChoiceInfo& c, const std::string& text,
                       Problem* problem) {
  const std::vector<std::string> names = FlagNames(c, text);
  for (const std::string& n : names) {
    if (!c.Allows(n))
      return InvalidArgumentError(std::string("--") + c.name + ": expected " +
                                  c.ExpectedText(false) + ", got '" +
                                  ClipForMessage(n) + "'");
  }
  c.set(names, problem);
  return Status::Ok();
}

}  // namespace

int Usage(const std::string& message) {
  std::cerr << "tebvs: " << ClipForMessage(message, 2000) << "\n";
  return kExitUsage;
}

int OutputError(const std::string& flag, const Status& status) {
  if (status.code() == StatusCode::kInvalidArgument)
    return Usage(flag + ": " + status.message());
  std::cerr << "tebvs: " << flag << ": " << status.message() << "\n";
  return kExitFailure;
}

StatusOr<int> ThreadCount(size_t jobs, int unset) {
  const int flag =
      FlagWasSet("threads") ? std::stoi(FlagString("threads")) : unset;
  if (flag < 0)
    return InvalidArgumentError(
        "--threads: expected a whole number >= 0 (0: every core), got " +
        std::to_string(flag));
  const int cores =
      std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int wanted = flag == 0 ? cores : flag;
  return std::max(1, std::min({wanted, cores,
                               static_cast<int>(std::min<size_t>(
                                   jobs, std::numeric_limits<int>::max()))}));
}

void RegisterParameterFlags() {
  static const bool registered = [] {
    const PlannerConfig defaults;
    FlagStorage& s = Storage();
    for (const ParamInfo& p : Parameters()) {
      const double d = p.Get(defaults);
      switch (p.type) {
        case ParamType::kDouble: {
          s.doubles.push_back(d);
          s.doubles.push_back(d);
          double* cur = &s.doubles[s.doubles.size() - 2];
          double* def = &s.doubles.back();
          gflags::FlagRegisterer reg(p.name, p.doc, "tebvs", cur, def);
          break;
        }
        case ParamType::kInt: {
          s.ints.push_back(static_cast<gflags::int32>(d));
          s.ints.push_back(static_cast<gflags::int32>(d));
          gflags::int32* cur = &s.ints[s.ints.size() - 2];
          gflags::int32* def = &s.ints.back();
          gflags::FlagRegisterer reg(p.name, p.doc, "tebvs", cur, def);
          break;
        }
        case ParamType::kBool: {
          s.bools.push_back(d != 0);
          s.bools.push_back(d != 0);
          bool* cur = &s.bools[s.bools.size() - 2];
          bool* def = &s.bools.back();
          gflags::FlagRegisterer reg(p.name, p.doc, "tebvs", cur, def);
          break;
        }
      }
    }
    RegisterChoiceFlags(&s);
    return true;
  }();
  (void)registered;
}

StatusOr<ParsedArgs> ParseArgs(int argc, char** argv) {
  ParsedArgs out;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h" || arg == "-help" ||
        arg == "--helpfull") {
      out.help = true;
      continue;
    }
    if (arg.size() < 2 || arg[0] != '-') {
      out.positional.push_back(arg);
      continue;
    }
    std::string body = arg.substr(arg[1] == '-' ? 2 : 1);
    std::string name = body, value;
    bool has_value = false;
    if (const size_t eq = body.find('='); eq != std::string::npos) {
      name = body.substr(0, eq);
      value = body.substr(eq + 1);
      has_value = true;
    }
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(name.c_str(), &info)) {
      // --noflag for booleans.
      if (!has_value && name.rfind("no", 0) == 0 &&
          gflags::GetCommandLineFlagInfo(name.substr(2).c_str(), &info) &&
          info.type == "bool") {
        name = name.substr(2);
        value = "false";
        has_value = true;
      } else {
        return InvalidArgumentError("unknown flag --" + name +
                                    " (see tebvs --help)");
      }
    }
    if (!has_value) {
      if (info.type == "bool") {
        value = "true";
      } else if (i + 1 < argc) {
        value = argv[++i];
      } else {
        return InvalidArgumentError("--" + name + ": expected a value");
      }
    }
    if (gflags::SetCommandLineOption(name.c_str(), value.c_str()).empty()) {
      return InvalidArgumentError("--" + name + ": expected " +
                                  (info.type == "bool"
                                       ? std::string("true or false")
                                       : "a value of type " + info.type) +
                                  ", got '" + ClipForMessage(value) + "'");
    }
  }
  return out;
}

bool FlagWasSet(const char* name) {
  gflags::CommandLineFlagInfo info;
  return gflags::GetCommandLineFlagInfo(name, &info) && !info.is_default;
}

std::string FlagString(const char* name) {
  std::string value;
  gflags::GetCommandLineOption(name, &value);
  return value;
}

Status ApplyParameterFlags(Problem* problem) {
  PlannerConfig* config = &problem->config;
  for (const ParamInfo& p : Parameters()) {
    if (!FlagWasSet(p.name)) continue;
    const std::string text = FlagString(p.name);
    double value = 0.0;
    if (p.type == ParamType::kBool) {
      value = text == "true" ? 1.0 : 0.0;
    } else {
      char* end = nullptr;
      value = std::strtod(text.c_str(), &end);
    }
    Status s = SetParameter(p, value, std::string("--") + p.name, config);
    if (!s.ok()) return s;
  }
  for (const ChoiceInfo& c : Choices()) {
    if (!c.has_flag || !FlagWasSet(c.name)) continue;
    Status s = ApplyChoiceFlag(c, FlagString(c.name), problem);
    if (!s.ok()) return s;
  }
  return ValidateConfig(*config);
}

namespace {

const char* TypeName(const ParamInfo& p) {
  return p.type == ParamType::kDouble ? "double"
         : p.type == ParamType::kInt  ? "int"
                                      : "bool";
}

std::string DefaultText(const ParamInfo& p) {
  const double d = p.Get(PlannerConfig());
  return p.type == ParamType::kBool ? (d != 0 ? "true" : "false")
                                    : FormatNumber(d);
}

}  // namespace

namespace {

nlohmann::ordered_json ParamJson(const ParamInfo& p) {
  nlohmann::ordered_json j;
  j["name"] = p.name;
  j["path"] = p.Path();
  j["type"] = TypeName(p);
  const double d = p.Get(PlannerConfig());
  if (p.type == ParamType::kBool) {
    j["default"] = d != 0;
  } else if (p.type == ParamType::kInt) {
    j["default"] = static_cast<int64_t>(d);
  } else {
    j["default"] = d;
  }
  if (p.type != ParamType::kBool) {
    // Unbounded ends are null.
    j["min"] = std::isfinite(p.min) ? nlohmann::ordered_json(p.min)
                                    : nlohmann::ordered_json();
    j["max"] = std::isfinite(p.max) && p.max < kParameterMagnitudeLimit
                   ? nlohmann::ordered_json(p.max)
                   : nlohmann::ordered_json();
    j["min_exclusive"] = p.min_exclusive;
  }
  j["range"] = p.RangeText();
  j["doc"] = p.doc;
  return j;
}

const char* TypeName(const ChoiceInfo& c) {
  return c.kind == ChoiceKind::kList ? "list" : "enum";
}

// A name option: its default is a string (null for none) or, for a list, an
// array; `values` the allowed names; `flag` whether it has one.
nlohmann::ordered_json ChoiceJson(const ChoiceInfo& c) {
  nlohmann::ordered_json j;
  j["name"] = c.name;
  j["path"] = c.path;
  j["type"] = TypeName(c);
  const std::vector<std::string> d = c.get(Problem());
  if (c.kind == ChoiceKind::kList) {
    j["default"] = d;
  } else {
    j["default"] =
        d.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(d[0]);
  }
  j["values"] = c.values;
  j["flag"] = c.has_flag;
  j["range"] = c.RangeText();
  j["doc"] = c.doc;
  return j;
}

}  // namespace

std::string ParamsText(bool json) {
  if (json) {
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    for (const ParamInfo& p : Parameters()) all.push_back(ParamJson(p));
    for (const ChoiceInfo& c : Choices()) all.push_back(ChoiceJson(c));
    return all.dump(1) + "\n";
  }
  std::ostringstream o;
  o << "name\ttype\tdefault\trange\tpath\tdoc\n";
  for (const ParamInfo& p : Parameters()) {
    o << p.name << "\t" << TypeName(p) << "\t" << DefaultText(p) << "\t"
      << p.RangeText() << "\t" << p.Path() << "\t" << p.doc << "\n";
  }
  for (const ChoiceInfo& c : Choices()) {
    o << c.name << "\t" << TypeName(c) << "\t" << c.DefaultText() << "\t"
      << c.RangeText() << "\t" << c.path << "\t" << c.doc << "\n";
  }
  return o.str();
}

std::string TebMappingText(bool json) {
  if (json) {
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    for (const TebMappingRow& r : TebLocalPlannerMapping()) {
      nlohmann::ordered_json row;
      row["field"] = r.field;
      row["group"] = r.group;
      row["kind"] = TebMappingKindName(r.kind);
      row["tebvs"] = r.tebvs;
      row["note"] = r.note;
      all.push_back(row);
    }
    return all.dump(1) + "\n";
  }
  std::ostringstream o;
  o << "field\tgroup\tkind\ttebvs\tnote\n";
  for (const TebMappingRow& r : TebLocalPlannerMapping()) {
    o << r.field << "\t" << r.group << "\t" << TebMappingKindName(r.kind)
      << "\t" << r.tebvs << "\t" << r.note << "\n";
  }
  return o.str();
}

RosParamsOptions RosParamsFlags(std::vector<std::string>* warnings,
                                std::vector<std::string>* files_read) {
  RosParamsOptions o;
  o.file = FlagString("ros_params");
  o.strict = FlagWasSet("strict") && FlagString("strict") == "true";
  o.warnings = warnings;
  o.files_read = files_read;
  return o;
}

void PrintWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings)
    std::cerr << "tebvs: warning: " << ClipForMessage(w, 2000) << "\n";
}

namespace {

// The program's own flags (not parameters), with the commands that read them.
struct CommandFlag {
  const char* flag;      // "--out (string) default \"\""
  const char* text;      // what it does
  const char* commands;  // space-separated commands that read it
};
constexpr CommandFlag kCommandFlags[] = {
    {"--out (string) default \"\"",
     "solve: write the result JSON to this file; sweep: the CSV or JSON "
     "Lines file (required); bench: write the CSV here",
     "solve sweep bench"},
    {"--reps (int) default 100", "timed plans per problem and stage", "bench"},
    {"--warm (int) default 10",
     "calls of one fresh planner per warm plan, the last timed (0: cold only)",
     "bench"},
    {"--svg (string) default \"\"",
     "solve: draw the solution here; sweep-summary: the plot of --metric",
     "solve sweep-summary"},
    {"--admm_svg (string) default \"\"", "draw the ADMM history here", "solve"},
    {"--out_dir (string)", "the output folder (required)", "simulate"},
    {"--planners (string) default from the scenario", "of dwa,teb,teb_vs",
     "simulate"},
    {"--seeds (int) default 1", "runs per planner, seeds seed .. seed + N - 1",
     "simulate sweep"},
    {"--threads (int)",
     "sweep: worker threads, 0: all cores; simulate: runs in parallel "
     "(default 1)",
     "simulate sweep"},
    {"--dump_problems (string) default \"\"",
     "write each TEB / TEB-VS cycle's problem here as "
     "<planner>_seed<S>_cycle<K>.json (tebvs solve replays it)",
     "simulate"},
    {"--dump_cycles (string) default all",
     "with --dump_problems, the cycles to write: 0-based indices (0,41) or "
     "'failed'",
     "simulate"},
    {"--plot_candidates_cycles (string) default \"\"",
     "with enable_homotopy_class_planning, write "
     "candidates_PLANNER_seedS_cycleC.svg in --out_dir at these 0-based "
     "cycles (10,50) of the first seed: every candidate band of TEB and "
     "TEB-VS, the chosen one bold",
     "simulate"},
    {"--plot_cycles (string) default \"\"",
     "draw in paths.svg, at these 0-based cycles (10,50) of each planner's "
     "first seed, the laser scan, the costmap's lethal cells and the "
     "planner's obstacle list beside the true obstacles",
     "simulate"},
    {"--grid (string)",
     "the space: name=v1,v2;name=start:step:end (with --random: name=lo:hi "
     "or name)",
     "sweep"},
    {"--random (int) default 0", "this many seeded random points of --grid",
     "sweep"},
    {"--seed (int) default 1", "seed of --random", "sweep"},
    {"--methods (string) default teb,teb_vs",
     "methods to run (scenarios: also dwa)", "sweep"},
    {"--shard (string) default \"\"", "run only part i of n (i/n)", "sweep"},
    {"--by (string)", "group rows by these parameters (required)",
     "sweep-summary"},
    {"--metric (string) default solve_time_ms (scenarios: time_s)",
     "objectives name[:min|max][,...] (default max for feasible, reached, "
     "min_clearance_m); the first picks the best among the successful rows "
     "and is plotted",
     "sweep-summary"},
    {"--baseline (string) default \"\"",
     "name=value[;name=value]: objectives as ratios to each problem's row at "
     "this setting",
     "sweep-summary"},
    {"--json (bool) default false", "print the parameters as JSON", "params"},
    {"--teb_local_planner (bool) default false",
     "print the teb_local_planner mapping table (field, group, kind, tebvs "
     "parameter, note; with --json as JSON)",
     "params"},
    {"--ros_params (string) default \"\"",
     "read this teb_local_planner YAML (flat or under TebLocalPlannerROS:) "
     "before the JSON fields; replaces the file's ros_params",
     "solve simulate sweep bench"},
    {"--strict (bool) default false",
     "keys of the teb_local_planner YAML that are not applied are an error "
     "(exit 2) instead of a warning",
     "solve simulate sweep bench"},
};

// The flags `command` reads (every flag without a command), one per line.
std::string CommandFlagsText(const std::string& command) {
  std::string out;
  for (const CommandFlag& f : kCommandFlags) {
    const std::string commands = std::string(" ") + f.commands + " ";
    if (!command.empty() &&
        commands.find(" " + command + " ") == std::string::npos)
      continue;
    out += std::string("  ") + f.flag + ": " + f.text + "\n";
  }
  return out;
}

// The help lines of the name options of `section`; one without a flag is
// listed without the "--".
std::string ChoiceHelp(const std::string& section) {
  std::string out;
  for (const ChoiceInfo& c : Choices()) {
    if (c.Section() != section) continue;
    out += std::string("  ") + (c.has_flag ? "--" : "") + c.name + " (" +
           TypeName(c) + ") default " + c.DefaultText() + ", " + c.RangeText() +
           ": " + c.doc + "\n";
  }
  return out;
}

}  // namespace

std::string HelpText(const std::string& command) {
  std::ostringstream o;
  o << "Usage:\n"
    << "  tebvs solve [PROBLEM.json] [--out FILE] [--svg PLOT.svg] "
       "[--admm_svg PLOT.svg]\n"
    << "        [--method=teb|teb_vs] [--PARAM=VALUE ...]\n"
    << "      Plans for PROBLEM.json (without it: the embedded demo problem, "
       "the paper's\n"
    << "      rotate-then-drive case) and prints the result JSON, or writes it "
       "to FILE;\n"
    << "      --svg draws the solution over the obstacles and map, "
       "--admm_svg TEB-VS's ADMM\n"
    << "      history (residuals, tolerances, rho).\n"
    << "  tebvs simulate [SCENARIO.json] --out_dir DIR "
       "[--planners=dwa,teb,teb_vs] [--seeds=N]\n"
    << "        [--threads=N] [--PARAM=VALUE ...]\n"
    << "      Drives a simulated robot with each planner (without a file: the "
       "embedded paper\n"
    << "      experiment) and writes report.json, report.md, a CSV trace per "
       "planner and seed,\n"
    << "      paths.svg and velocities.svg to DIR. docs/simulation.md.\n"
    << "  tebvs params [--json]\n"
    << "      Lists every parameter: name, type, default, range, JSON path, "
       "doc (tab-separated,\n"
    << "      or a JSON array).\n"
    << "  tebvs sweep PROBLEM.json|GLOB... --out FILE.csv|.jsonl "
       "[--grid=SPACE] [--random=N --seed=S]\n"
    << "        [--methods=teb,teb_vs] [--threads=N] [--shard=i/n]\n"
    << "      Plans every problem with every method at every point of the "
       "space, one row per job;\n"
    << "      resumes a partial FILE. SPACE: name=v1,v2;name=start:step:end "
       "(with --random:\n"
    << "      name=lo:hi or name for its declared range). docs/sweeps.md.\n"
    << "  tebvs sweep-summary FILE... --by=PARAM[,PARAM] "
       "[--metric=NAME[:min|max][,...]]\n"
    << "        [--baseline=PARAM=VALUE] [--svg=PLOT.svg]\n"
    << "      Mean and spread of the metrics per method and setting, the best "
       "among the\n"
    << "      successful rows marked; --svg: a line plot (one --by) or "
       "heatmaps (two).\n"
    << "  tebvs bench PROBLEM.json... [--method=teb|teb_vs] [--reps=N] "
       "[--warm=K]\n"
    << "        [--out=FILE.csv] [--PARAM=VALUE ...]\n"
    << "      Times plans in-process: cold (a fresh planner, one plan) and "
       "warm (a fresh\n"
    << "      planner called K times, the K-th timed), N each; prints min, "
       "median, max [ms],\n"
    << "      poses, duration and the worst limit excesses per problem and "
       "stage; --out: CSV.\n"
    << "  tebvs --help | tebvs solve --help\n\n"
    << "Exit codes: 0 a result was written (its status says how good it is), 2 "
       "invalid input\n"
    << "or usage, 1 any other failure.\n\n"
    << "Flags of " << (command.empty() ? "tebvs" : "tebvs " + command) << ":\n"
    << CommandFlagsText(command) << "\n"
    << "Parameters (each overrides the field of the same name in the problem "
       "or scenario\nfile; [dwa] and [simulation] are read by tebvs "
       "simulate):\n";
  o << "\n  [problem]\n" << ChoiceHelp("problem");
  std::string section;
  for (const ParamInfo& p : Parameters()) {
    if (section != p.section) {
      section = p.section;
      o << "\n  [" << (section == "obstacles" ? "obstacle_options" : section)
        << "]\n"
        << ChoiceHelp(section);
    }
    o << "  --" << p.name << " (" << TypeName(p) << ") default "
      << DefaultText(p) << ", " << p.RangeText() << ": " << p.doc << "\n";
  }
  return o.str();
}

}  // namespace tebvs::app
