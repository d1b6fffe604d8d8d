#!/usr/bin/env bash
# Installs the dependencies, builds tebvs (Release) and runs the embedded default: the paper's
# experiment in closed loop (examples/paper_experiment.json: a TurtleBot2-like robot turns from
# facing -x at (2, 5) and drives to (9, 5)) with DWA, classic TEB and TEB-VS, one seed each.
# Prints the report (endpoint errors, planning times, the paper's velocity-variation table) and
# writes traces and plots to build/demo/. Then plans the same manoeuvre once and draws it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DTEBVS_BUILD_TESTS=OFF -DTEBVS_BUILD_BENCH=OFF >/dev/null
cmake --build build --target tebvs_app
./build/tebvs simulate --out_dir build/demo
./build/tebvs solve --out build/demo/solution.json --svg build/demo/solution.svg
echo "plots: build/demo/paths.svg, build/demo/velocities.svg, build/demo/solution.svg;" \
     "traces: build/demo/trace_*.csv; report: build/demo/report.json"
