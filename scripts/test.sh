#!/usr/bin/env bash
# Installs the dependencies, builds everything (Release, -Wall -Wextra) and runs all tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
# Explicit ON: scripts/demo.sh configures the same build/ with tests off, and the cache keeps it.
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DTEBVS_BUILD_TESTS=ON \
  -DTEBVS_BUILD_BENCH=ON >/dev/null
cmake --build build
ctest --test-dir build --output-on-failure --no-tests=error -j2
