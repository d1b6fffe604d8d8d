// `tebvs simulate [SCENARIO.json] --out_dir DIR [--planners=dwa,teb,teb_vs]
// [--seeds=N] [--threads=N] [--PARAM=...]` (docs/simulation.md). Without a
// scenario it runs the embedded paper experiment
// (examples/paper_experiment.json). Returns the program's exit code.
#ifndef TEBVS_APPS_SIMULATE_COMMAND_H_
#define TEBVS_APPS_SIMULATE_COMMAND_H_

#include <string>
#include <vector>

namespace tebvs::app {

int RunSimulate(const std::vector<std::string>& inputs);

}  // namespace tebvs::app

#endif  // TEBVS_APPS_SIMULATE_COMMAND_H_
