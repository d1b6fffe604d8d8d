#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/, ASan + UBSan), replays the inputs kept in
# test/data/fuzz/<target>/ (each once: the inputs that crashed a target once, a regression test),
# then runs each target from a seed corpus made of examples/, test/data/, test/fuzz/seeds/ and
# ../shared/datasets/. Fails on any crash, leak, timeout, out-of-memory or undefined behaviour; the
# input that did it is left in build-fuzz/artifacts/, the log in build-fuzz/fuzz_<target>.log, and
# a line per target (executions, seconds, cov, ft, corpus) in build-fuzz/fuzz_summary.txt.
# Usage: test/fuzz/run.sh [SECONDS] [--runs=N] [--targets=a,b] [--replay] [-- libFuzzer flags]
#   SECONDS       time per target (default 60, as CI runs it: seven targets, about 7 minutes).
#   --runs=N      the long run: each target until N executions (libFuzzer's -runs=N), with no
#                 time limit unless SECONDS is also given (then whichever comes first). The
#                 documented run (docs/design.md, "Fuzzing: the long run"): --runs=1000000.
#   --targets=... only these targets (names without fuzz_: problem_json,pgm,...).
#   --replay      only build and replay test/data/fuzz/; no fuzzing.
# One run at a time: each rebuilds build-fuzz/corpus/.
set -euo pipefail
cd "$(dirname "$0")/../.."
all_targets=(problem_json ros_map sweep_grid scenario_json pgm sweep_rows ros_params)
seconds=""
runs=""
replay_only=0
targets=("${all_targets[@]}")
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --) shift; extra=("$@"); break ;;
    --runs=*) runs=${1#--runs=} ;;
    --targets=*) IFS=, read -r -a targets <<< "${1#--targets=}" ;;
    --replay) replay_only=1 ;;
    [0-9]*) seconds=$1 ;;
    *) echo "run.sh: unknown argument '$1' (see the header of test/fuzz/run.sh)" >&2; exit 2 ;;
  esac
  shift
done
for t in "${targets[@]}"; do
  case " ${all_targets[*]} " in
    *" $t "*) ;;
    *) echo "run.sh: no target '$t' (${all_targets[*]})" >&2; exit 2 ;;
  esac
done
if [ -n "$runs" ]; then
  limits=(-runs="$runs")
  [ -n "$seconds" ] && limits+=(-max_total_time="$seconds")
else
  limits=(-max_total_time="${seconds:-60}")
fi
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
cmake --build build-fuzz --target "${targets[@]/#/fuzz_}"

corpus=build-fuzz/corpus
rm -rf "$corpus"
for t in "${all_targets[@]}"; do mkdir -p "$corpus/$t"; done
mkdir -p build-fuzz/artifacts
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
# Scenario seeds: the example scenarios and paper experiments, the test scenarios good and bad,
# and a few BARN worlds (whole files: they are scenarios).
cp examples/*scenario*.json examples/paper_experiment*.json test/data/scenarios/*.json \
  test/data/bad_scenarios/*.json "$corpus/scenario_json/"
for f in $(ls ../shared/datasets/barn/barn_*.json 2>/dev/null | head -5); do
  cp "$f" "$corpus/scenario_json/$(basename "$f")"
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

# PGM seeds: a 32 x 32 crop from the middle of each map's image (binary P5, header comment
# kept), the same crop with 2-byte pixels (maxval 65535), and small ASCII P2 images.
python3 - "$corpus/pgm" examples/maps/room.pgm ../shared/datasets/maps/*/map.pgm <<'PY'
import os, re, sys
out, images = sys.argv[1], sys.argv[2:]
def write(name, data):
    open(os.path.join(out, name), "wb").write(data)
for k, path in enumerate(p for p in images if os.path.isfile(p)):
    data = open(path, "rb").read()
    m = re.match(rb"P5\s+(?:#[^\n]*\n\s*)*(\d+)\s+(\d+)\s+(\d+)\s", data)
    if not m or int(m.group(3)) > 255:
        continue
    w, h, mx = int(m.group(1)), int(m.group(2)), int(m.group(3))
    px = data[m.end():]
    cw, ch = min(w, 32), min(h, 32)
    x0, y0 = (w - cw) // 2, (h - ch) // 2
    crop = b"".join(px[(y0 + r) * w + x0:(y0 + r) * w + x0 + cw] for r in range(ch))
    write("p5_%d" % k, b"P5\n# crop of %s\n%d %d\n%d\n" % (os.path.basename(path).encode(), cw, ch, mx) + crop)
    wide = b"".join(((v * 65535) // mx).to_bytes(2, "big") for v in crop)
    write("p5_16bit_%d" % k, b"P5\n%d %d\n65535\n" % (cw, ch) + wide)
write("p2_3x2", b"P2\n3 2\n255\n0 128 255\n255 128 0\n")
write("p2_comments", b"P2\n# CREATOR: tebvs fuzz seed\n4 # width\n3\n# maxval next\n15\n"
      b"0 0 0 15\n# a row\n7 7 7 7\n15 0 15 0\n")
write("p2_16bit", b"P2 2 2 65535 0 65535\n32768 1\n")
write("p5_1x1", b"P5 1 1 1 \x01")
PY

# Sweep-row seeds: a mode byte (bit 0: JSON Lines, else CSV), then a file's text. The output of
# `tebvs sweep examples/straight.json --grid='dt_ref=0.2,0.3'` in both formats (kept in
# test/fuzz/seeds/), a CSV with quoted fields, and a JSON line nested 200 deep (to be refused).
{ printf '\0'; cat test/fuzz/seeds/sweep_rows/sweep.csv; } > "$corpus/sweep_rows/csv"
{ printf '\1'; cat test/fuzz/seeds/sweep_rows/sweep.jsonl; } > "$corpus/sweep_rows/jsonl"
{ printf '\0'; printf '%s\n' 'job,key,method,status' '0,"a,b|c",teb,"say ""ok"""' '1,,teb_vs,'; } \
  > "$corpus/sweep_rows/quoted"
python3 -c 'import sys; sys.stdout.write("\x01{\"job\":" + "[" * 200 + "]" * 200 + "}\n")' \
  > "$corpus/sweep_rows/deep"
# ROS parameter seeds: the teb_local_planner YAML files of the tests (tutorial, TurtleBot3,
# Jackal, namespaced, broken ones) and of examples/.
cp test/data/ros_params/*.yaml "$corpus/ros_params/" 2>/dev/null || true
cp examples/*.yaml "$corpus/ros_params/" 2>/dev/null || true
# Regression: every kept input once (libFuzzer runs the files given as arguments once each).
# Inputs that no longer crash become seeds too (one that still does would stop the fuzzing).
status=0
for target in "${targets[@]}"; do
  kept=()
  if [ -d "test/data/fuzz/fuzz_$target" ]; then
    mapfile -t kept < <(find "test/data/fuzz/fuzz_$target" -type f | sort)
  fi
  [ ${#kept[@]} -gt 0 ] || continue
  echo "fuzz_$target: replaying ${#kept[@]} kept input(s) from test/data/fuzz/fuzz_$target/"
  if ! build-fuzz/test/fuzz/fuzz_$target -rss_limit_mb=2048 -timeout=10 "${kept[@]}" \
       > build-fuzz/replay_$target.log 2>&1; then
    status=1
    echo "fuzz_$target: a kept input still fails (build-fuzz/replay_$target.log):"
    tail -40 build-fuzz/replay_$target.log
  else
    cp "${kept[@]}" "$corpus/$target/"
  fi
done
[ $replay_only = 1 ] && exit $status

: > build-fuzz/fuzz_summary.txt
for target in "${targets[@]}"; do
  echo "fuzz_$target: ${limits[*]}"
  result=ok
  if ! build-fuzz/test/fuzz/fuzz_$target "$corpus/$target" "${limits[@]}" \
       -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
       -artifact_prefix=build-fuzz/artifacts/$target- "${extra[@]}" 2> build-fuzz/fuzz_$target.log; then
    status=1
    result=FAILED
    tail -40 build-fuzz/fuzz_$target.log
  fi
  # The last status line (#N ... cov: C ft: F corp: U/B) and "Done N runs in S second(s)".
  line=$(grep -E '^#[0-9]+.*cov: ' build-fuzz/fuzz_$target.log | tail -1 || true)
  done_line=$(grep -E '^Done [0-9]+ runs' build-fuzz/fuzz_$target.log | tail -1 || true)
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' build-fuzz/fuzz_$target.log | tail -1)
  units=$(sed -n 's/^stat::number_of_executed_units: *//p' build-fuzz/fuzz_$target.log | tail -1)
  summary="fuzz_$target: $result; ${done_line:-${units:-?} runs}; $(echo "$line" |
    grep -oE 'cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[0-9]+[a-zA-Z]*' || true); peak RSS ${rss:-?} MB"
  echo "$summary" | tee -a build-fuzz/fuzz_summary.txt
done
exit $status
