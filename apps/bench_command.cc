#include "apps/bench_command.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <utility>

#include "admm/admm.h"
#include "apps/flags.h"
#include "collision/occupancy_map.h"
#include "core/file_io.h"
#include "core/problem_json.h"
#include "homotopy/class_planner.h"

namespace tebvs::app {
namespace {

constexpr int kMaxReps = 1000000;
constexpr int kMaxWarm = 100000;

long MinorFaults() {
  struct rusage u;
  return ::getrusage(RUSAGE_SELF, &u) == 0 ? u.ru_minflt : 0;
}

// Plans `problem` with `planner` and returns the wall time of Plan() alone
// and the page faults it took (counted outside the timed part).
StatusOr<Result> TimedPlan(ClassPlanner* planner, const Problem& problem,
                           double* ms, long* faults) {
  const long f0 = MinorFaults();
  const auto t0 = std::chrono::steady_clock::now();
  StatusOr<Result> r = planner->Plan(problem);
  const auto t1 = std::chrono::steady_clock::now();
  *faults = MinorFaults() - f0;
  *ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  return r;
}

// The forward and backward velocity excess of the trajectory's segments (the
// last point carries the goal velocity, not a segment's).
std::pair<double, double> VelocityExcess(const Result& r,
                                         const RobotOptions& robot) {
  double fwd = 0.0, back = 0.0;
  for (size_t i = 0; i + 1 < r.trajectory.size(); ++i) {
    const double v = r.trajectory[i].v;
    fwd = std::max(fwd, v - robot.max_vel_x);
    back = std::max(back, -v - robot.max_vel_x_backwards);
  }
  return {fwd, back};
}

// Folds one timed plan into `row`: the worst excesses, the last plan's size.
void AddPlan(const Result& r, const RobotOptions& robot, BenchRow* row) {
  const auto [fwd, back] = VelocityExcess(r, robot);
  row->max_vel_viol = std::max(row->max_vel_viol, fwd);
  row->max_vel_back_viol = std::max(row->max_vel_back_viol, back);
  row->max_theta_viol =
      std::max(row->max_theta_viol, r.violations.angular_velocity);
  row->max_acc_viol = std::max(row->max_acc_viol, r.violations.acceleration);
  row->max_theta_acc_viol =
      std::max(row->max_theta_acc_viol, r.violations.angular_acceleration);
  row->poses = r.stats.poses;
  row->duration_s = r.duration;
  row->status = PlanStatusName(r.status);
}

void SetTimes(std::vector<double> ms, BenchRow* row) {
  row->first_ms = ms.front();
  std::sort(ms.begin(), ms.end());
  const size_t n = ms.size();
  row->t_min_ms = ms.front();
  row->t_max_ms = ms.back();
  row->t_median_ms = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
}

// One stage: `reps` fresh planners, each called `calls` times, the last call
// timed.
StatusOr<BenchRow> RunStage(const Problem& problem, const std::string& stage,
                            int reps, int calls) {
  BenchRow row;
  row.stage = stage;
  row.reps = reps;
  row.method = MethodName(problem.method);
  std::vector<double> times;
  times.reserve(reps);
  for (int rep = 0; rep < reps; ++rep) {
    // One band, or one per class with enable_homotopy_class_planning.
    ClassPlanner planner;
    double ms = 0.0;
    long faults = 0;
    for (int call = 0; call < calls; ++call) {
      StatusOr<Result> r = TimedPlan(&planner, problem, &ms, &faults);
      if (!r.ok()) return r.status();
      if (call + 1 == calls) AddPlan(*r, problem.config.robot, &row);
    }
    times.push_back(ms);
    if (rep == 0) row.first_faults = faults;
    row.last_faults = faults;
  }
  SetTimes(std::move(times), &row);
  return row;
}

// The CSV's columns, each with its value; header and lines are made from it.
std::vector<std::pair<const char*, std::string>> CsvCells(const BenchRow& r) {
  auto num = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4f", v);
    return std::string(buf);
  };
  return {{"scenario", r.scenario},
          {"stage", r.stage},
          {"reps", std::to_string(r.reps)},
          {"t_min_ms", num(r.t_min_ms)},
          {"t_median_ms", num(r.t_median_ms)},
          {"t_max_ms", num(r.t_max_ms)},
          {"poses", std::to_string(r.poses)},
          {"duration_s", num(r.duration_s)},
          {"max_vel_viol", num(r.max_vel_viol)},
          {"max_vel_back_viol", num(r.max_vel_back_viol)},
          {"max_theta_viol", num(r.max_theta_viol)},
          {"max_acc_viol", num(r.max_acc_viol)},
          {"max_theta_acc_viol", num(r.max_theta_acc_viol)},
          {"method", r.method}};
}

// A count flag's value in [lo, hi]: "--reps: expected 1 to 1000000, got 0".
StatusOr<int> CountFlag(const char* name, int lo, int hi) {
  const long v = std::strtol(FlagString(name).c_str(), nullptr, 10);
  if (v < lo || v > hi)
    return InvalidArgumentError(
        std::string("--") + name + ": expected " + std::to_string(lo) + " to " +
        std::to_string(hi) + ", got " + std::to_string(v));
  return static_cast<int>(v);
}

std::string ScenarioName(const std::string& file) {
  return std::filesystem::path(file).stem().string();
}

}  // namespace

StatusOr<std::vector<BenchRow>> BenchProblem(const Problem& problem,
                                             const std::string& scenario,
                                             int reps, int warm) {
  if (reps < 1 || warm < 0)
    return InvalidArgumentError("bench: reps must be >= 1 and warm >= 0");
  std::vector<BenchRow> rows;
  for (const auto& [stage, calls] :
       {std::pair<const char*, int>{"cold", 1}, {"warm", warm}}) {
    if (calls == 0) continue;
    StatusOr<BenchRow> row = RunStage(problem, stage, reps, calls);
    if (!row.ok()) return row.status();
    row->scenario = scenario;
    rows.push_back(std::move(row).value());
  }
  return rows;
}

std::string BenchCsv(const std::vector<BenchRow>& rows) {
  std::string out;
  const auto header = CsvCells(BenchRow());
  for (size_t i = 0; i < header.size(); ++i)
    out += std::string(i ? "," : "") + header[i].first;
  out += "\n";
  for (const BenchRow& r : rows) {
    const auto cells = CsvCells(r);
    for (size_t i = 0; i < cells.size(); ++i)
      out += (i ? "," : "") + cells[i].second;
    out += "\n";
  }
  return out;
}

std::string BenchTable(const std::vector<BenchRow>& rows) {
  std::string out =
      "| scenario | method | stage | reps | min [ms] | median [ms] | max [ms] "
      "| poses | duration [s] | vel | vel back | omega | acc | omega acc | "
      "status |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | "
      "--- | --- | --- | --- |\n";
  char buf[512];
  for (const BenchRow& r : rows) {
    std::snprintf(buf, sizeof buf,
                  "| %s | %s | %s | %d | %.3f | %.3f | %.3f | %d | %.2f | "
                  "%.3f | %.3f | %.3f | %.3f | %.3f | %s |\n",
                  r.scenario.c_str(), r.method.c_str(), r.stage.c_str(), r.reps,
                  r.t_min_ms, r.t_median_ms, r.t_max_ms, r.poses, r.duration_s,
                  r.max_vel_viol, r.max_vel_back_viol, r.max_theta_viol,
                  r.max_acc_viol, r.max_theta_acc_viol, r.status.c_str());
    out += buf;
  }
  return out;
}

int RunBench(const std::vector<std::string>& inputs) {
  if (inputs.empty()) return Usage("bench needs PROBLEM.json files");
  StatusOr<int> reps = CountFlag("reps", 1, kMaxReps);
  if (!reps.ok()) return Usage(reps.status().message());
  StatusOr<int> warm = CountFlag("warm", 0, kMaxWarm);
  if (!warm.ok()) return Usage(warm.status().message());
  // Every problem is read and checked before the first plan.
  std::vector<Problem> problems;
  std::vector<std::string> read_files = inputs;
  // The teb_local_planner YAML (--ros_params or a file's ros_params) is read
  // as by solve, and is an input --out must not replace.
  std::vector<std::string> warnings;
  const RosParamsOptions ros = RosParamsFlags(&warnings, &read_files);
  for (const std::string& f : inputs) {
    StatusOr<Problem> p = LoadProblemFile(f, ros);
    if (!p.ok()) return Usage(p.status().message());
    PrintWarnings(warnings);
    warnings.clear();
    if (Status s = LoadMapFiles(&*p, &read_files); !s.ok())
      return Usage(f + ": " + s.message());
    if (Status s = ApplyParameterFlags(&*p); !s.ok())
      return Usage(s.message().rfind("--", 0) == 0 ? s.message()
                                                   : f + ": " + s.message());
    problems.push_back(std::move(p).value());
  }
  const std::string out = FlagString("out");
  if (!out.empty()) {
    if (Status s = CheckOutputPath(out, read_files).status(); !s.ok())
      return OutputError("--out", s);
  }
  std::vector<BenchRow> rows;
  for (size_t i = 0; i < problems.size(); ++i) {
    StatusOr<std::vector<BenchRow>> r =
        BenchProblem(problems[i], ScenarioName(inputs[i]), *reps, *warm);
    if (!r.ok()) {
      const Status& s = r.status();
      if (s.code() == StatusCode::kInvalidArgument ||
          s.code() == StatusCode::kNotFound)
        return Usage(inputs[i] + ": " + s.message());
      std::cerr << "tebvs: " << inputs[i] << ": " << s.message() << "\n";
      return kExitFailure;
    }
    rows.insert(rows.end(), r->begin(), r->end());
  }
  if (!out.empty()) {
    if (Status s = WriteFileAtomically(out, BenchCsv(rows)); !s.ok()) {
      std::cerr << "tebvs: " << s.message() << "\n";
      return kExitFailure;
    }
  }
  std::cout << BenchTable(rows);
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "tebvs: cannot write to stdout\n";
    return kExitFailure;
  }
  // The first plan of the process pays for what later plans find ready.
  const BenchRow& f = rows.front();
  std::fprintf(stderr,
               "tebvs: bench: first plan of the process %.3f ms, %ld page "
               "faults (%s %s; its median %.3f ms, its last plan %ld page "
               "faults)\n",
               f.first_ms, f.first_faults, f.scenario.c_str(), f.stage.c_str(),
               f.t_median_ms, f.last_faults);
  return kExitOk;
}

}  // namespace tebvs::app
