#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/, ASan + UBSan) and runs each for
# SECONDS (default 60) from a seed corpus made of examples/, test/data/ and ../shared/datasets/.
# Fails on any crash, leak, timeout, out-of-memory or undefined behaviour; the input that did it
# is left in build-fuzz/artifacts/. Usage: test/fuzz/run.sh [SECONDS] [-- extra libFuzzer flags]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
shift || true
[ "${1:-}" = "--" ] && shift
extra=("$@")
bash scripts/deps.sh
# clang and its runtime (libFuzzer), from Debian 12's packages.
if ! command -v clang++ >/dev/null ||
   ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  $sudo apt-get update -q >/dev/null
  $sudo apt-get install -y -q clang libclang-rt-14-dev >/dev/null
fi
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DTEBVS_FUZZ=ON -DTEBVS_SANITIZE=address,undefined \
  -DTEBVS_BUILD_TESTS=OFF -DTEBVS_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz --target fuzz_problem_json fuzz_ros_map fuzz_sweep_grid

corpus=build-fuzz/corpus
rm -rf "$corpus"
mkdir -p "$corpus/problem_json" "$corpus/ros_map" "$corpus/sweep_grid" build-fuzz/artifacts
cp examples/*.json test/data/bad/*.json test/data/scenarios/*.json \
  test/data/bad_scenarios/*.json "$corpus/problem_json/"
cp ../shared/bench/*.json "$corpus/problem_json/" 2>/dev/null || true
# BARN scenarios, whole (scenario seeds) and their "problem" section (problem seeds); a few, to
# keep the corpus small.
for f in $(ls ../shared/datasets/barn/barn_*.json 2>/dev/null | head -20); do
  python3 -c 'import json,sys; print(json.dumps(json.load(open(sys.argv[1]))["problem"]))' "$f" \
    > "$corpus/problem_json/$(basename "$f")" || true
done
for f in $(ls ../shared/datasets/barn/barn_*.json 2>/dev/null | head -3); do
  cp "$f" "$corpus/problem_json/scenario_$(basename "$f")"
done
# Map seeds: YAML, NUL, PGM. The real maps' YAML with a small crop of their image, and the
# example room.
i=0
for yaml in examples/maps/room.yaml ../shared/datasets/maps/*/map.yaml; do
  [ -f "$yaml" ] || continue
  pgm="$(dirname "$yaml")/$(sed -n 's/^image: *//p' "$yaml" | tr -d '\r"')"
  [ -f "$pgm" ] || continue
  python3 - "$yaml" "$pgm" "$corpus/ros_map/seed_$i" <<'PY'
import re, sys
yaml, pgm, out = sys.argv[1:]
text = re.sub(r"(?m)^image:.*$", "image: map.pgm", open(yaml).read())
data = open(pgm, "rb").read()
# Keep headers and at most 64 x 64 pixels: rewrite a binary P5 image to a crop.
m = re.match(rb"P5\s+(?:#[^\n]*\n\s*)*(\d+)\s+(\d+)\s+(\d+)\s", data)
if m:
    w, h, mx = int(m.group(1)), int(m.group(2)), int(m.group(3))
    px = data[m.end():]
    cw, ch = min(w, 64), min(h, 64)
    crop = b"".join(px[r * w:r * w + cw] for r in range(ch))
    data = b"P5\n%d %d\n%d\n" % (cw, ch, mx) + crop
open(out, "wb").write(text.encode() + b"\0" + data)
PY
  i=$((i + 1))
done

# Grid seeds: a mode byte (bit 0: random), then the --grid text.
printf '\0%s' 'weight_kinematics_nh=100,1000;dt_ref=0.1:0.1:0.5' > "$corpus/sweep_grid/grid"
printf '\0%s' 'no_inner_iterations=1:2:7,10;teb_autosize=true,false' > "$corpus/sweep_grid/mixed"
printf '\x81%s' 'dt_ref=0.1:0.5;no_inner_iterations=2:6' > "$corpus/sweep_grid/random"
printf '\x01%s' 'dt_ref;max_vel_x=0.2:0.5' > "$corpus/sweep_grid/declared"

status=0
for target in problem_json ros_map sweep_grid; do
  echo "fuzz_$target: ${seconds} s"
  if ! build-fuzz/test/fuzz/fuzz_$target "$corpus/$target" -max_total_time="$seconds" \
       -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
       -artifact_prefix=build-fuzz/artifacts/$target- "${extra[@]}" 2> build-fuzz/fuzz_$target.log; then
    status=1
    tail -40 build-fuzz/fuzz_$target.log
  fi
  grep -E "stat::number_of_executed_units|Done [0-9]+ runs" build-fuzz/fuzz_$target.log | tail -2 || true
done
exit $status
