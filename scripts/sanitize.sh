#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/), then
# the multi-threaded tests under ThreadSanitizer (build-tsan/). Any sanitizer report fails.
# Debug-level optimization (-O1) keeps the stacks readable and the build fast enough for CI.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
common=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1
        -DTEBVS_BUILD_TESTS=ON -DTEBVS_BUILD_BENCH=OFF)
cmake -S . -B build-asan "${common[@]}" -DTEBVS_SANITIZE=address,undefined >/dev/null
cmake --build build-asan
ctest --test-dir build-asan --output-on-failure --no-tests=error -j2
cmake -S . -B build-tsan "${common[@]}" -DTEBVS_SANITIZE=thread >/dev/null
cmake --build build-tsan --target collision_tests teb_tests admm_tests sim_tests homotopy_tests
ctest --test-dir build-tsan --output-on-failure --no-tests=error -j2 -R 'Thread'
