// Command-line flags of the tebvs program. Every parameter of the registry
// (core/parameters.h) is registered as a gflags flag of the same name at
// start-up, so the file format, the flags and --help cannot drift apart. Flags
// live in apps/ only.
#ifndef TEBVS_APPS_FLAGS_H_
#define TEBVS_APPS_FLAGS_H_

#include <string>
#include <vector>

#include "core/options.h"
#include "core/problem.h"
#include "core/problem_json.h"
#include "core/status.h"

namespace tebvs::app {

// Exit codes of every command (../shared/spec/problem-format.md).
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

// Prints "tebvs: MESSAGE" on stderr (clipped to 2000 characters); returns
// kExitUsage.
int Usage(const std::string& message);

// Prints "tebvs: FLAG: message" for an output path that failed its check:
// kExitUsage for a path that is wrong as given (a directory, an input),
// kExitFailure for one that cannot be written (a missing folder).
int OutputError(const std::string& flag, const Status& status);

// The worker threads of a command with `jobs` jobs: --threads (0: every core;
// `unset` when the flag is not given), at most the job count and the machine's
// cores (std::thread::hardware_concurrency). A negative count is an error, the
// same in every command.
StatusOr<int> ThreadCount(size_t jobs, int unset);

// Registers the registry flags with gflags (once per process): one per
// numeric or boolean option, one string flag per name option with a flag.
void RegisterParameterFlags();

// Parses argv: `--name=value`, `--name value`, `--bool_flag`, `--nobool_flag`;
// everything else is positional. Unknown flags and bad values are usage errors.
// `help` is set by
// --help / -h.
struct ParsedArgs {
  std::vector<std::string> positional;
  bool help = false;
};
StatusOr<ParsedArgs> ParseArgs(int argc, char** argv);

// Applies the registry flags that were set on the command line to `problem`,
// each checked against its range ("--max_vel_x: must be > 0, got -1") or its
// names ("--kinematics: expected one of diff_drive, car_like, omni, got
// 'tank'"; a list flag is comma-separated, --admm_split=velocity,acceleration,
// and empty for none), then the cross-field rules.
Status ApplyParameterFlags(Problem* problem);

// The flags of the program's own (not registry): --out, --svg.
std::string FlagString(const char* name);
bool FlagWasSet(const char* name);

// Help text listing every flag with its default and range.
std::string HelpText(const std::string& command);

// `tebvs params`: one tab-separated line per registered parameter (name, type,
// default, range, JSON path, doc) after a header line, or with `json` an array
// of objects with the same fields plus numeric min / max (null when unbounded)
// and min_exclusive; then the name options (type enum or list, default "none"
// when empty; in JSON also `values` and `flag`).
std::string ParamsText(bool json);

// `tebvs params --teb_local_planner`: the teb_local_planner mapping table
// (core/teb_local_planner_table.h), one tab-separated line per field (field,
// group, kind, tebvs parameter, note) after a header line, or with `json` an
// array of objects with the same keys.
std::string TebMappingText(bool json);

// --ros_params and --strict as the readers' options; `warnings` and
// `files_read` receive what the readers report.
RosParamsOptions RosParamsFlags(std::vector<std::string>* warnings,
                                std::vector<std::string>* files_read);

// "tebvs: warning: ..." on stderr, one line each.
void PrintWarnings(const std::vector<std::string>& warnings);

}  // namespace tebvs::app

#endif  // TEBVS_APPS_FLAGS_H_
