// The `tebvs sweep` and `tebvs sweep-summary` commands (flags in apps/flags.cc,
// documentation in docs/sweeps.md). Both return the program's exit code.
#ifndef TEBVS_APPS_SWEEP_COMMAND_H_
#define TEBVS_APPS_SWEEP_COMMAND_H_

#include <string>
#include <vector>

namespace tebvs::app {

// `inputs`: problem files or glob patterns.
int RunSweep(const std::vector<std::string>& inputs);
// `inputs`: sweep output files (shards are merged).
int RunSweepSummary(const std::vector<std::string>& inputs);

}  // namespace tebvs::app

#endif  // TEBVS_APPS_SWEEP_COMMAND_H_
