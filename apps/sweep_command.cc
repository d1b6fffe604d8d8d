// `tebvs sweep` and `tebvs sweep-summary`: the job runner (threads, ordered
// output, resume, progress) over apps/sweep.h.
#include "apps/sweep_command.h"

#include <fcntl.h>
#include <glob.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <thread>

#include "admm/admm.h"
#include "apps/flags.h"
#include "apps/sweep.h"
#include "apps/sweep_summary.h"
#include "collision/occupancy_map.h"
#include "core/file_io.h"
#include "core/problem_json.h"
#include "core/strict_json.h"
#include "sim/scenario_json.h"
#include "sim/simulator.h"

namespace tebvs::app {
namespace {

using Clock = std::chrono::steady_clock;

// Files and glob patterns, each pattern's matches sorted; a pattern that
// matches nothing is an error.
StatusOr<std::vector<std::string>> ExpandInputs(
    const std::vector<std::string>& patterns) {
  std::vector<std::string> out;
  for (const std::string& p : patterns) {
    glob_t g{};
    const int rc = glob(p.c_str(), 0, nullptr, &g);
    std::vector<std::string> matches;
    if (rc == 0) {
      for (size_t i = 0; i < g.gl_pathc; ++i) matches.push_back(g.gl_pathv[i]);
    }
    globfree(&g);
    if (matches.empty()) return InvalidArgumentError(p + ": no such file");
    std::sort(matches.begin(), matches.end());
    out.insert(out.end(), matches.begin(), matches.end());
  }
  return out;
}

// Methods (problems: teb, teb_vs) or planners (scenarios: also dwa).
StatusOr<std::vector<std::string>> ParseMethods(const std::string& text,
                                                bool scenarios) {
  std::vector<std::string> out;
  std::string cur;
  for (size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && text[i] != ',') {
      cur += text[i];
      continue;
    }
    if (MethodFromName(cur) || (scenarios && cur == "dwa")) {
      if (std::find(out.begin(), out.end(), cur) != out.end())
        return InvalidArgumentError("--methods: '" + cur + "' listed twice");
      out.push_back(cur);
    } else if (cur == "dwa") {
      return InvalidArgumentError(
          "--methods: dwa runs on scenarios (tebvs simulate files) only");
    } else {
      return InvalidArgumentError(
          std::string("--methods: expected ") +
          (scenarios ? "dwa, teb and/or teb_vs" : "teb and/or teb_vs") +
          ", got '" + cur + "'");
    }
    cur.clear();
  }
  return out;
}

// A scenario file has a "problem" object at its root; anything else is read
// as a problem (and its errors reported as such).
bool IsScenarioFile(const std::string& path) {
  StatusOr<std::string> text = ReadFileLimited(path, kMaxJsonFileBytes);
  nlohmann::json j;
  return text.ok() && ParseStrictJson(*text, &j).ok() && j.is_object() &&
         j.contains("problem") && j["problem"].is_object();
}

// Appends `text` to the open file `fd`.
bool Append(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// The sweep's output, open for appending and locked (flock) so that a second
// sweep on it stops instead of running every job again; closed (and unlocked)
// with the object.
class LockedOutput {
 public:
  ~LockedOutput() {
    if (fd_ >= 0) ::close(fd_);
  }
  // InvalidArgument when another process holds the lock.
  Status Open(const std::string& path) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0)
      return InternalError(
          path + ": cannot open for writing: " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno == EWOULDBLOCK)
        return InvalidArgumentError(
            path +
            ": in use by another tebvs sweep (locked); wait for it or "
            "use another --out");
      return InternalError(path + ": cannot lock: " + std::strerror(errno));
    }
    return Status::Ok();
  }
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

std::string Duration(double s) {
  char buf[32];
  if (s < 120) {
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  } else {
    std::snprintf(buf, sizeof buf, "%.0f min", s / 60);
  }
  return buf;
}

// A bar on a terminal, a line every 5 s otherwise.
class Progress {
 public:
  explicit Progress(int total) : total_(total), tty_(isatty(fileno(stderr))) {}
  void Update(int done, bool final) {
    const double t =
        std::chrono::duration<double>(Clock::now() - start_).count();
    if (!final && !tty_ && t - last_ < 5.0) return;
    if (!final && tty_ && t - last_ < 0.1) return;
    last_ = t;
    const double rate = t > 0 ? done / t : 0.0;
    const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
    char buf[160];
    if (tty_) {
      const int width = 30;
      const int filled = total_ ? width * done / total_ : width;
      std::string bar(filled, '#');
      bar += std::string(width - filled, '.');
      std::snprintf(buf, sizeof buf, "\r[%s] %d/%d jobs, %.1f jobs/s, ETA %s ",
                    bar.c_str(), done, total_, rate, Duration(eta).c_str());
      std::fputs(buf, stderr);
      if (final) std::fputs("\n", stderr);
    } else {
      std::snprintf(buf, sizeof buf,
                    "tebvs sweep: %d/%d jobs, %.1f jobs/s, ETA %s\n", done,
                    total_, rate, Duration(eta).c_str());
      std::fputs(buf, stderr);
    }
    std::fflush(stderr);
  }

 private:
  int total_;
  bool tty_;
  Clock::time_point start_ = Clock::now();
  double last_ = -1e9;
};

// A registry flag's error as the solve command words it: a flag's own range
// names the flag; a cross-field rule names the JSON path, in `file`.
std::string FlagMessage(const std::string& file, const std::string& message) {
  return message.rfind("--", 0) == 0 ? message : file + ": " + message;
}

}  // namespace

int RunSweep(const std::vector<std::string>& inputs) {
  if (inputs.empty())
    return Usage("sweep needs PROBLEM.json or SCENARIO.json files or globs");
  const std::string out_path = FlagString("out");
  if (out_path.empty()) return Usage("sweep needs --out FILE (.csv or .jsonl)");
  const bool jsonl =
      out_path.size() >= 6 && out_path.substr(out_path.size() - 6) == ".jsonl";
  const int random = std::stoi(FlagString("random"));
  if (random < 0) return Usage("--random: expected a count >= 0");
  StatusOr<std::vector<SweepAxis>> axes =
      ParseGrid(FlagString("grid"), random > 0);
  if (!axes.ok()) return Usage(axes.status().message());
  if (random > 0 && axes->empty())
    return Usage("--random: name the parameters to sample in --grid");
  if (Status s = CheckSpaceSize(*axes, random); !s.ok())
    return Usage(s.message());
  StatusOr<Shard> shard = ParseShard(FlagString("shard"));
  if (!shard.ok()) return Usage(shard.status().message());
  if (Status s = ThreadCount(1, 0).status(); !s.ok()) return Usage(s.message());
  const int seeds = std::stoi(FlagString("seeds"));

  StatusOr<std::vector<std::string>> files = ExpandInputs(inputs);
  if (!files.ok()) return Usage(files.status().message());
  // Problems or scenarios (tebvs simulate files), not both.
  const bool scenarios = IsScenarioFile(files->front());
  for (const std::string& f : *files) {
    if (IsScenarioFile(f) != scenarios)
      return Usage(f + ": is a " + (scenarios ? "problem" : "scenario") +
                   " and " + files->front() + " a " +
                   (scenarios ? "scenario" : "problem") +
                   ": sweep one kind at a time");
  }
  if (seeds < 1 || seeds > 100000)
    return Usage("--seeds: expected 1 to 100000, got " + std::to_string(seeds));
  if (!scenarios && seeds != 1)
    return Usage("--seeds: problems have no seed (scenarios only)");
  StatusOr<std::vector<std::string>> methods =
      ParseMethods(!FlagWasSet("methods") && scenarios ? "dwa,teb,teb_vs"
                                                       : FlagString("methods"),
                   scenarios);
  if (!methods.ok()) return Usage(methods.status().message());
  if (FlagWasSet("method"))
    return Usage("--method: tebvs sweep runs the methods of --methods");
  // Registry flags apply to every input, between its file and the grid
  // point; one both flagged and swept would be silently overridden.
  for (const SweepAxis& a : *axes) {
    if (FlagWasSet(a.param->name))
      return Usage(std::string("--") + a.param->name +
                   ": also swept by --grid; give it in one place");
  }
  // Load and check every input with every point before any job runs.
  std::vector<Problem> problems;
  std::vector<std::string> read_files = *files;  // inputs, maps included
  std::vector<Scenario> scenario_list;
  std::vector<int64_t> base_seeds;
  const std::vector<std::vector<double>> points =
      SweepPoints(*axes, random, std::stoull(FlagString("seed")));
  // The teb_local_planner YAML (--ros_params or each file's ros_params) is an
  // input too; its warnings are printed once per file read.
  std::vector<std::string> warnings;
  const RosParamsOptions ros = RosParamsFlags(&warnings, &read_files);
  for (const std::string& f : *files) {
    PlannerConfig config;
    if (scenarios) {
      StatusOr<Scenario> sc = LoadScenarioFile(f, ros);
      if (!sc.ok()) return Usage(sc.status().message());
      if (Status s = LoadMapFiles(&sc->problem, &read_files); !s.ok())
        return Usage(f + ": " + s.message());
      if (Status s = ApplyParameterFlags(&sc->problem); !s.ok())
        return Usage(FlagMessage(f, ScenarioMessage(s.message())));
      config = sc->problem.config;
      base_seeds.push_back(sc->seed);
      scenario_list.push_back(std::move(sc).value());
    } else {
      StatusOr<Problem> p = LoadProblemFile(f, ros);
      if (!p.ok()) return Usage(p.status().message());
      if (Status s = LoadMapFiles(&*p, &read_files); !s.ok())
        return Usage(f + ": " + s.message());
      if (Status s = ApplyParameterFlags(&*p); !s.ok())
        return Usage(FlagMessage(f, s.message()));
      config = p->config;
      problems.push_back(std::move(p).value());
    }
    for (const auto& pt : points) {
      PlannerConfig c = config;
      if (Status s = ApplyPoint(*axes, pt, &c); !s.ok())
        return Usage(f + ": " +
                     (scenarios ? ScenarioMessage(s.message()) : s.message()));
    }
  }
  // One warning per distinct file (--ros_params is read with every input).
  std::sort(warnings.begin(), warnings.end());
  warnings.erase(std::unique(warnings.begin(), warnings.end()), warnings.end());
  PrintWarnings(warnings);
  // A regular file (it is appended to and read back on resume), not an input
  // (the map files read included); checked before any job runs.
  if (Status s = CheckOutputPath(out_path, read_files, true).status(); !s.ok())
    return OutputError("--out", s);
  std::vector<SweepJob> all =
      MakeJobs(*files, *methods, points, base_seeds, seeds);
  std::vector<SweepJob> jobs = SelectShard(all, *shard);
  const std::vector<std::string> columns = RowColumns(*axes, scenarios);

  // Resume: keep the complete rows of an existing file, skip their jobs. The
  // file is locked first: a second sweep on it exits here.
  LockedOutput out;
  if (Status s = out.Open(out_path); !s.ok()) {
    if (s.code() == StatusCode::kInvalidArgument) return Usage(s.message());
    std::cerr << "tebvs: " << s.message() << "\n";
    return kExitFailure;
  }
  std::set<std::string> done;
  bool write_header = !jsonl;
  struct stat st;
  if (::fstat(out.fd(), &st) == 0 && st.st_size > 0) {
    StatusOr<RowTable> old = ReadRows(out_path);
    if (!old.ok()) return Usage(old.status().message());
    if (!old->columns.empty() && old->columns != columns)
      return Usage(out_path +
                   ": its columns are not this sweep's (another grid?); "
                   "use another --out");
    const auto key_col =
        std::find(columns.begin(), columns.end(), "key") - columns.begin();
    for (const auto& row : old->rows) done.insert(row[key_col]);
    write_header = !jsonl && old->columns.empty();
    // Drop a last line cut off by an interrupted run.
    StatusOr<std::string> text = ReadFileLimited(out_path, kMaxRowsFileBytes);
    if (!text.ok()) return Usage(text.status().message());
    const size_t keep =
        text->rfind('\n') == std::string::npos ? 0 : text->rfind('\n') + 1;
    if (keep != text->size() &&
        ::ftruncate(out.fd(), static_cast<off_t>(keep)) != 0) {
      std::cerr << "tebvs: " << out_path << ": cannot drop its cut-off line\n";
      return kExitFailure;
    }
  }
  std::vector<SweepJob> pending;
  for (const SweepJob& j : jobs)
    if (!done.count(j.Key(*axes))) pending.push_back(j);
  const int threads = *ThreadCount(pending.size(), 0);
  bool write_ok = true;
  int write_errno = 0;
  if (write_header) write_ok = Append(out.fd(), CsvLine(columns) + "\n");
  if (!write_ok) write_errno = errno;
  std::fprintf(
      stderr,
      "tebvs sweep: %zu jobs in all, %zu in this shard, %zu already in "
      "%s, %zu to run on %d threads\n",
      all.size(), jobs.size(), jobs.size() - pending.size(), out_path.c_str(),
      pending.size(), threads);

  std::map<std::string, size_t> problem_of;
  for (size_t i = 0; i < files->size(); ++i) problem_of[(*files)[i]] = i;
  std::vector<std::optional<std::vector<std::string>>> rows(pending.size());
  std::mutex mu;
  std::condition_variable cv;
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t k = next++; k < pending.size(); k = next++) {
      const SweepJob& job = pending[k];
      std::vector<std::string> row;
      if (scenarios) {
        // Each run with its own planners and robot: nothing is shared.
        Scenario sc = scenario_list[problem_of[job.problem]];
        StatusOr<RunResult> r =
            ApplyPoint(*axes, job.values, &sc.problem.config).ok()
                ? Simulate(sc, job.method, job.seed)
                : StatusOr<RunResult>(InvalidArgumentError("point"));
        row = r.ok() ? ScenarioRowValues(job, *axes, r->metrics)
                     : ErrorRowValues(job, *axes, true);
      } else {
        Problem p = problems[problem_of[job.problem]];
        p.method = MethodFromName(job.method).value_or(Method::kTeb);
        // Each job in its own planner: nothing is shared between jobs.
        StatusOr<Result> r =
            ApplyPoint(*axes, job.values, &p.config).ok()
                ? MakePlanner().Plan(p)
                : StatusOr<Result>(InvalidArgumentError("point"));
        row = r.ok() ? RowValues(job, *axes, *r)
                     : ErrorRowValues(job, *axes, false);
      }
      std::lock_guard<std::mutex> lock(mu);
      rows[k] = std::move(row);
      cv.notify_one();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  Progress progress(static_cast<int>(pending.size()));
  for (size_t k = 0; k < pending.size(); ++k) {
    std::vector<std::string> row;
    {
      std::unique_lock<std::mutex> lock(mu);
      cv.wait(lock, [&] { return rows[k].has_value(); });
      row = std::move(*rows[k]);
      rows[k].reset();
    }
    // Rows go out in job order whatever the thread count.
    write_ok = write_ok &&
               Append(out.fd(),
                      (jsonl ? JsonLine(columns, row) : CsvLine(row)) + "\n");
    if (!write_ok) {
      // A full disk: stop handing out jobs (the ones running finish) rather
      // than run the rest of the sweep for nothing.
      write_errno = errno;
      next = pending.size();
      break;
    }
    progress.Update(static_cast<int>(k + 1), false);
  }
  for (std::thread& t : pool) t.join();
  if (!write_ok) {
    std::cerr << "tebvs: " << out_path
              << ": write failed: " << std::strerror(write_errno) << "\n";
    return kExitFailure;
  }
  progress.Update(static_cast<int>(pending.size()), true);
  return kExitOk;
}

namespace {

// "a,b" as {"a", "b"}.
std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out(1);
  for (char c : text) {
    if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// The rows of every file, rows with the same key once (shards merge).
StatusOr<RowTable> MergeRows(const std::vector<std::string>& inputs) {
  RowTable merged;
  std::set<std::string> keys;
  for (const std::string& f : inputs) {
    StatusOr<RowTable> t = ReadRows(f);
    if (!t.ok()) return t.status();
    if (merged.columns.empty()) merged.columns = t->columns;
    if (t->columns != merged.columns)
      return InvalidArgumentError(f + ": other columns than " + inputs[0]);
    const auto key_col =
        std::find(t->columns.begin(), t->columns.end(), "key") -
        t->columns.begin();
    for (auto& row : t->rows) {
      if (key_col < static_cast<long>(row.size()) &&
          !keys.insert(row[key_col]).second)
        continue;
      merged.rows.push_back(std::move(row));
    }
  }
  return merged;
}

// --by, --metric and --baseline as summary options for `rows`.
StatusOr<SummaryOptions> SummaryFlags(const RowTable& rows) {
  SummaryOptions o;
  o.by = SplitList(FlagString("by"));
  for (const std::string& b : o.by)
    if (b.empty())
      return InvalidArgumentError("--by: expected PARAM[,PARAM], got '" +
                                  FlagString("by") + "'");
  // Scenario rows (closed-loop runs) default to the time of the run.
  const bool scenario_rows = std::find(rows.columns.begin(), rows.columns.end(),
                                       "reached") != rows.columns.end();
  const std::string metric = FlagWasSet("metric") || !scenario_rows
                                 ? FlagString("metric")
                                 : std::string("time_s");
  StatusOr<std::vector<Objective>> objectives = ParseObjectives(
      metric, scenario_rows ? ScenarioMetricNames() : MetricNames());
  if (!objectives.ok()) return objectives.status();
  o.objectives = std::move(objectives).value();
  if (!FlagString("baseline").empty()) {
    StatusOr<std::map<std::string, std::string>> b =
        ParseBaseline(FlagString("baseline"));
    if (!b.ok()) return b.status();
    o.baseline = std::move(b).value();
  }
  return o;
}

}  // namespace

int RunSweepSummary(const std::vector<std::string>& inputs) {
  if (inputs.empty())
    return Usage("sweep-summary needs the sweep output files");
  if (FlagString("by").empty())
    return Usage("sweep-summary needs --by=PARAM[,PARAM]");
  const std::string svg = FlagString("svg");
  const size_t by_count = SplitList(FlagString("by")).size();
  if (!svg.empty() && by_count > 2)
    return Usage(
        "--svg: plots one --by parameter (lines) or two (heatmaps), "
        "got " +
        std::to_string(by_count));
  if (!svg.empty()) {
    if (Status s = CheckOutputPath(svg, inputs).status(); !s.ok())
      return OutputError("--svg", s);
  }
  StatusOr<RowTable> merged = MergeRows(inputs);
  if (!merged.ok()) return Usage(merged.status().message());
  StatusOr<SummaryOptions> options = SummaryFlags(*merged);
  if (!options.ok()) return Usage(options.status().message());
  StatusOr<std::vector<SummaryGroup>> groups = Summarize(*merged, *options);
  if (!groups.ok()) return Usage(groups.status().message());
  const std::string title = SummaryTitle(*merged, *options, *groups);
  std::cout << SummaryTable(*groups, *options, title);
  if (!svg.empty()) {
    if (Status s =
            WriteFileAtomically(svg, SummarySvg(*groups, *options, title));
        !s.ok()) {
      std::cerr << "tebvs: " << s.message() << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace tebvs::app
