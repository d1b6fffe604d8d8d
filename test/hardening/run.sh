#!/usr/bin/env bash
# Hardening regression cases of the tebvs program: hostile and extreme inputs, special
# outputs (devices, FIFOs, symbolic links, inputs as outputs), a full disk, concurrent
# writers. Usage: run.sh TEBVS_BINARY SOURCE_DIR [CASE_NAME_SUBSTRING...]
#
# Contract checked: exit 0 a result was written; 2 invalid input or usage (one line on
# stderr naming the file); 1 other failures (full disk); never a signal; on exit != 0 no
# output is created or changed.
#
# Safety: everything is written inside one `mktemp -d` folder, removed at exit. Every
# tebvs run is under `timeout` and `ulimit -v`. Devices are made with mknod inside the
# folder (a copy of /dev/null's numbers); /dev/zero is only ever read.
set -u

if [ $# -lt 2 ]; then
  echo "usage: $0 TEBVS_BINARY SOURCE_DIR [CASE_FILTER...]" >&2
  exit 2
fi
BIN=$(readlink -f "$1")
SRC=$(readlink -f "$2")
shift 2
FILTERS=("$@")
if [ ! -x "$BIN" ]; then
  echo "hardening: $BIN is not an executable" >&2
  exit 2
fi
EX="$SRC/examples"
NPROC=$(nproc)
# Address-space limits: the default one and the tighter one of the large inputs. A
# sanitizer build reserves terabytes of shadow memory, so there they are off.
VMEM_BIG=6000000
VMEM_SMALL=2000000
if ldd "$BIN" 2>/dev/null | grep -qE 'lib(asan|tsan|hwasan)'; then
  echo "NOTE: $BIN is a sanitizer build: no ulimit -v"
  VMEM_BIG=unlimited
  VMEM_SMALL=unlimited
fi

T=$(mktemp -d) || exit 1
BG_PIDS=()
cleanup() {
  local p
  for p in "${BG_PIDS[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$T"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
cd "$T" || exit 1

PASSED=0
FAILED=0
SKIPPED=0
CASE=""   # current case name
C=""      # the case's working folder ($T/NAME): what the program may write to
L=""      # the case's log folder ($T/NAME.log): stdout, stderr, snapshots
RC=0      # exit code of the last tb run
ELAPSED=0 # its wall time [s]

# HARDENING_VERBOSE=1: a PASS line also shows the last run's stderr.
pass() {
  if [ "${HARDENING_VERBOSE:-0}" = 1 ] && [ -s "$L/stderr" ]; then
    echo "PASS $CASE [${ELAPSED}s, stderr: $(errhead)]"
  else
    echo "PASS $CASE"
  fi
  PASSED=$((PASSED + 1))
}
fail() { echo "FAIL $CASE: $*"; FAILED=$((FAILED + 1)); }
skip() { echo "SKIP $CASE: $*"; SKIPPED=$((SKIPPED + 1)); }

# The first 240 bytes of the last run's stderr, on one line.
errhead() { head -c 240 "$L/stderr" | tr '\n\0\r' '   '; }

# tb TIMEOUT VMEM_KB ARGS...: runs tebvs in $C with those limits; sets RC and ELAPSED.
tb() {
  local to=$1 vm=$2 t0 t1
  shift 2
  t0=$(date +%s.%N)
  # (the group's 2>/dev/null silences bash's own "Segmentation fault" report)
  { (cd "$C" && ulimit -v "$vm" && exec timeout -k 5 "$to" "$BIN" "$@") \
    >"$L/stdout" 2>"$L/stderr" </dev/null; } 2>/dev/null
  RC=$?
  t1=$(date +%s.%N)
  ELAPSED=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
}
# The default limits: 60 s, 6 GB of address space.
tbd() { tb 60 "$VMEM_BIG" "$@"; }

# A listing of a folder that changes when anything in it is created, removed, replaced
# or rewritten (type, size, inode, mtime, link target, checksum of regular files).
snap() {
  (
    cd "$1" || exit 1
    find . -type d -printf '%p d\n'
    find . ! -type d -printf '%p %y %s %i %T@ %l\n'
    find . -type f -exec md5sum {} +
  ) | LC_ALL=C sort
}
snap_before() { snap "$C" >"$L/before"; }
# Fails the case (returns 1) when $C changed since snap_before.
unchanged() {
  snap "$C" >"$L/after"
  if ! cmp -s "$L/before" "$L/after"; then
    fail "exit $RC but the folder changed: $(diff "$L/before" "$L/after" | grep '^[<>]' |
      head -4 | tr '\n' ' ')"
    return 1
  fi
  return 0
}

# Fails the case (returns 1) when the last run was killed by a signal or timed out.
no_signal() {
  if [ "$RC" -ge 124 ]; then
    fail "killed or timed out (exit $RC after ${ELAPSED}s): $(errhead)"
    return 1
  fi
  return 0
}

# expect2 [NAME...]: exit 2, exactly one line on stderr containing every NAME (fixed
# strings; an argument "A|B" needs A or B), and nothing in $C changed.
expect2() {
  no_signal || return 1
  if [ "$RC" -ne 2 ]; then
    fail "exit $RC, expected 2 (${ELAPSED}s); stderr: $(errhead)"
    return 1
  fi
  local lines
  lines=$(grep -c '' "$L/stderr")
  if [ "$lines" -ne 1 ]; then
    fail "exit 2 but $lines lines on stderr, expected 1: $(errhead)"
    return 1
  fi
  local n alt found
  for n in "$@"; do
    found=0
    IFS='|' read -r -a alts <<<"$n"
    for alt in "${alts[@]}"; do
      if grep -qF -- "$alt" "$L/stderr"; then found=1; fi
    done
    if [ "$found" -eq 0 ]; then
      fail "exit 2 but stderr does not name '$n': $(errhead)"
      return 1
    fi
  done
  unchanged || return 1
  return 0
}

# expect0 OUTFILE: exit 0 and OUTFILE a result JSON without NaN/Infinity (NaN written as
# null counts: null is allowed only for min_clearance).
expect0() {
  no_signal || return 1
  if [ "$RC" -ne 0 ]; then
    fail "exit $RC, expected 0 (${ELAPSED}s); stderr: $(errhead)"
    return 1
  fi
  local why
  if ! why=$(result_ok "$1"); then
    fail "exit 0 but $why"
    return 1
  fi
  return 0
}

# result_ok FILE: FILE is a result JSON object with a status and no non-finite number.
result_ok() {
  python3 - "$1" <<'EOF'
import json, math, sys
def const(tok):
    raise ValueError("non-finite token " + tok)
try:
    with open(sys.argv[1], "rb") as f:
        raw = f.read()
    d = json.loads(raw.decode("utf-8"), parse_constant=const)
except Exception as e:
    print("not valid JSON (%s)" % str(e)[:150])
    sys.exit(1)
if not isinstance(d, dict) or "status" not in d:
    print("not a result object")
    sys.exit(1)
bad = []
def walk(x, path):
    if isinstance(x, dict):
        for k, v in x.items():
            walk(v, path + "/" + k)
    elif isinstance(x, list):
        for i, v in enumerate(x):
            walk(v, path + "/" + str(i))
    elif x is None:
        if path != "/min_clearance":
            bad.append(path + "=null")
    elif isinstance(x, float) and not math.isfinite(x):
        bad.append(path + "=" + repr(x))
    elif isinstance(x, str) and x.strip().lower() in ("nan", "-nan", "inf", "-inf", "infinity"):
        bad.append(path + "=" + x)
walk(d, "")
if bad:
    print("non-finite values (NaN is written as null): " + ", ".join(bad[:5]) +
          (" (%d in all)" % len(bad) if len(bad) > 5 else ""))
    sys.exit(1)
EOF
}

# jget FILE EXPR: prints EXPR evaluated on the JSON in FILE (as d).
jget() {
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"
}

# mkproblem FILE PYTHON: writes examples/straight.json modified by PYTHON (acting on p).
mkproblem() {
  python3 - "$EX/straight.json" "$1" "$2" <<'EOF'
import json, sys
p = json.load(open(sys.argv[1]))
exec(sys.argv[3])
with open(sys.argv[2], "w") as f:
    json.dump(p, f)
EOF
}

# mkscenario FILE PYTHON: examples/crossing_scenario.json modified by PYTHON (on s).
mkscenario() {
  python3 - "$EX/crossing_scenario.json" "$1" "$2" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
exec(sys.argv[3])
with open(sys.argv[2], "w") as f:
    json.dump(s, f)
EOF
}

# mkdev PATH: a character device like /dev/null at PATH (returns 1 if it cannot be
# made or written).
mkdev() {
  mknod "$1" c 1 3 2>/dev/null || return 1
  [ -c "$1" ] || return 1
  (echo probe >"$1") 2>/dev/null || return 1
  return 0
}

# A background reader of a FIFO: start_reader FIFO GOT; stop_reader waits up to 5 s
# for it to see the end of the data, then kills it.
READER=""
start_reader() {
  timeout 30 cat "$1" >"$2" 2>/dev/null &
  READER=$!
  BG_PIDS+=("$READER")
  sleep 0.2
}
stop_reader() {
  local i
  for i in $(seq 50); do
    kill -0 "$READER" 2>/dev/null || break
    sleep 0.1
  done
  kill "$READER" 2>/dev/null
  wait "$READER" 2>/dev/null
}

# The problems and scenarios most cases start from.
PROB="$EX/straight.json"
SCEN="$EX/crossing_scenario.json"
SIMFAST=(--planners=teb --max_time=2)

# ---------------------------------------------------------------------------------------
# Input limits: exit 2 quickly and with little memory.

case_problem_devzero() {
  tb 20 "$VMEM_SMALL" solve /dev/zero --out o.json
  expect2 "/dev/zero" && pass
}

case_summary_devzero() {
  tb 20 "$VMEM_SMALL" sweep-summary /dev/zero --by=dt_ref
  expect2 "/dev/zero" && pass
}

case_map_yaml_image_devzero() {
  printf 'image: /dev/zero\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' >"$L/m.yaml"
  cp "$L/m.yaml" "$C/m.yaml"
  mkproblem "$C/p.json" 'p["map"] = {"yaml": "m.yaml"}'
  snap_before
  tb 20 "$VMEM_SMALL" solve p.json --out o.json
  expect2 "/dev/zero|m.yaml" && pass
}

# (An addition of this script: the map YAML itself endless.)
case_map_yaml_is_devzero() {
  mkproblem "$C/p.json" 'p["map"] = {"yaml": "/dev/zero"}'
  snap_before
  tb 20 "$VMEM_SMALL" solve p.json --out o.json
  expect2 "/dev/zero" && pass
}

case_coord_point_obstacle_1e155() {
  mkproblem "$C/p.json" 'p["obstacles"] = [{"type": "point", "position": [0, 5]}, {"type": "point", "position": [1e155, 5]}]'
  snap_before
  tbd solve p.json --out o.json
  expect2 "p.json" "/obstacles/1" && pass
}

case_coord_goal_1e7() {
  mkproblem "$C/p.json" 'p["goal"]["x"] = 1e7'
  snap_before
  tbd solve p.json --out o.json
  expect2 "p.json" "/goal/x" && pass
}

case_coord_goal_1e9() {
  mkproblem "$C/p.json" 'p["goal"]["x"] = 1e9'
  snap_before
  tbd solve p.json --out o.json
  expect2 "p.json" "/goal/x" && pass
}

map_resolution_case() {
  mkproblem "$C/p.json" "p['map'] = {'resolution': $1, 'origin': [0, 0], 'width': 3, 'height': 2, 'data': [0, 100, 0, 0, 0, 100]}"
  snap_before
  tbd solve p.json --out o.json
  expect2 "p.json" "/map" && pass
}
case_map_resolution_1e300() { map_resolution_case 1e300; }
case_map_resolution_1e200() { map_resolution_case 1e200; }

case_many_point_obstacles_1e6() {
  python3 - "$EX/straight.json" "$C/p.json" <<'EOF'
import json, sys
p = json.load(open(sys.argv[1]))
body = json.dumps(p)[:-1]
with open(sys.argv[2], "w") as f:
    f.write(body + ', "obstacles": [')
    f.write(",".join('{"type":"point","position":[%d.5,%d.25]}' % (i % 1000, i // 1000)
                     for i in range(1000000)))
    f.write("]}")
EOF
  snap_before
  tb 20 "$VMEM_SMALL" solve p.json --out o.json
  expect2 "p.json" && pass
}

case_initial_path_1e5() {
  mkproblem "$C/p.json" 'p["initial_path"] = [[4.0 * i / 99999, 0.0] for i in range(100000)]'
  snap_before
  tb 20 "$VMEM_SMALL" solve p.json --out o.json
  expect2 "p.json" "/initial_path" && pass
}

case_footprint_polygon_1e6() {
  mkproblem "$C/p.json" 'p["robot"]["footprint"] = {"type": "polygon", "vertices": [[-1e6, -1e6], [1e6, -1e6], [1e6, 1e6], [-1e6, 1e6]]}'
  snap_before
  tb 20 "$VMEM_SMALL" solve p.json --out o.json
  expect2 "p.json" "/robot/footprint" && pass
}

case_polygon_obstacle_1e6_vertices() {
  mkproblem "$C/p.json" '
import math
n = 1000000
p["obstacles"] = [{"type": "polygon", "vertices": [[round(2 + 0.5 * math.cos(2 * math.pi * i / n), 9), round(3 + 0.5 * math.sin(2 * math.pi * i / n), 9)] for i in range(n)]}]'
  snap_before
  tb 20 "$VMEM_SMALL" solve p.json --out o.json
  expect2 "p.json" "/obstacles/0" && pass
}

case_deep_json_problem() {
  python3 -c 'import sys; n = 100000; open(sys.argv[1], "w").write("{\"robot\": " + "[" * n + "]" * n + "}")' "$C/p.json"
  snap_before
  tb 20 "$VMEM_SMALL" solve p.json --out o.json
  expect2 "p.json" && pass
}

case_deep_jsonl_summary() {
  python3 -c 'import sys; n = 100000; open(sys.argv[1], "w").write("{\"job\": " + "[" * n + "]" * n + "}\n")' "$C/rows.jsonl"
  snap_before
  tb 20 "$VMEM_SMALL" sweep-summary rows.jsonl --by=dt_ref
  expect2 "rows.jsonl" && pass
}

case_duplicate_keys() {
  python3 - "$EX/straight.json" "$C/p.json" <<'EOF'
import json, sys
p = json.load(open(sys.argv[1]))
text = json.dumps(p)
# the goal twice, the second one elsewhere
text = text[:-1] + ', "goal": {"x": 2.0, "y": 1.0, "theta": 0.0}}'
open(sys.argv[2], "w").write(text)
EOF
  snap_before
  tbd solve p.json --out o.json
  expect2 "p.json" "goal" && pass
}

case_nul_and_garbage_after_json() {
  cp "$PROB" "$C/p.json"
  printf '\000garbage{"x": 1}' >>"$C/p.json"
  snap_before
  tbd solve p.json --out o.json
  expect2 "p.json" && pass
}

# pgm_p2_case NAME TOKEN: a 3x2 P2 map whose third pixel is TOKEN.
pgm_p2_case() {
  printf 'image: m.pgm\nresolution: 0.5\norigin: [-1.0, -1.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' >"$C/m.yaml"
  printf 'P2\n3 2\n255\n255 255 %s\n255 255 255\n' "$1" >"$C/m.pgm"
  mkproblem "$C/p.json" 'p["map"] = {"yaml": "m.yaml"}'
  snap_before
  tbd solve p.json --out o.json
}
# The control: the same map with a valid token is accepted (so the three cases below
# fail for the token, not for the map).
case_pgm_p2_valid_control() {
  pgm_p2_case 254
  expect0 "$C/o.json" && pass
}
case_pgm_p2_non_numeric() {
  pgm_p2_case abc
  expect2 "m.pgm" && pass
}
case_pgm_p2_negative() {
  pgm_p2_case -5
  expect2 "m.pgm" && pass
}
case_pgm_p2_above_maxval() {
  pgm_p2_case 300
  expect2 "m.pgm" && pass
}

case_map_yaml_directory_solve() {
  mkdir "$C/somedir"
  mkproblem "$C/p.json" 'p["map"] = {"yaml": "somedir"}'
  snap_before
  tbd solve p.json --out o.json
  expect2 "somedir" && pass
}

case_map_yaml_directory_simulate() {
  mkdir "$C/somedir"
  mkscenario "$C/s.json" 's["problem"]["map"] = {"yaml": "somedir"}'
  snap_before
  tbd simulate s.json --out_dir sim "${SIMFAST[@]}"
  expect2 "somedir" && pass
}

case_map_yaml_directory_sweep() {
  mkdir "$C/somedir"
  mkproblem "$C/p.json" 'p["map"] = {"yaml": "somedir"}'
  snap_before
  tbd sweep p.json --grid="dt_ref=0.2,0.3" --out s.csv
  expect2 "somedir" && pass
}

case_method_50mb() {
  python3 -c '
import json, sys
p = json.load(open(sys.argv[1]))
p["method"] = "x" * (50 << 20)
json.dump(p, open(sys.argv[2], "w"))' "$PROB" "$C/p.json"
  snap_before
  tb 20 "$VMEM_SMALL" solve p.json --out o.json
  local size
  size=$(stat -c %s "$L/stderr")
  if [ "$size" -ge 1000 ]; then
    no_signal && fail "exit $RC, stderr is $size bytes (expected < 1000)"
    return
  fi
  expect2 "p.json" && pass
}

# ---------------------------------------------------------------------------------------
# Valid but extreme: a result.

zero_weights_case() {
  tbd solve "$PROB" --out o.json --method="$1" --weight_max_vel_x=0 \
    --weight_max_vel_theta=0 --weight_acc_lim_x=0 --weight_acc_lim_theta=0 \
    --weight_optimaltime=0
  expect0 "$C/o.json" && pass
}
case_zero_weights_teb() { zero_weights_case teb; }
case_zero_weights_teb_vs() { zero_weights_case teb_vs; }

# poses_case MAX FLAGS...: a result with stats.poses <= MAX.
poses_case() {
  local max=$1 poses
  shift
  tb "${POSES_TIMEOUT:-60}" "$VMEM_BIG" solve "$PROB" --out o.json "$@"
  expect0 "$C/o.json" || return
  poses=$(jget "$C/o.json" 'd["stats"]["poses"]')
  if [ "$poses" -gt "$max" ]; then
    fail "stats.poses is $poses, expected <= $max"
    return
  fi
  pass
}
case_dt_ref_0_01() { poses_case 500 --dt_ref=0.01 --dt_hysteresis=0.001 --dt_min=0.001; }
case_dt_ref_1e_3_max_samples_100() {
  poses_case 100 --dt_ref=1e-3 --dt_hysteresis=1e-4 --dt_min=1e-4 --max_samples=100
}
case_dt_ref_1e_6() { POSES_TIMEOUT=30 poses_case 500 --dt_ref=1e-6 --dt_hysteresis=1e-7 --dt_min=1e-7; }

case_far_goal_time_budget() {
  mkproblem "$C/p.json" 'p["goal"]["x"] = 1e5'
  tb 20 "$VMEM_BIG" solve p.json --out o.json --max_solve_time=0.05
  expect0 "$C/o.json" || return
  if awk -v e="$ELAPSED" 'BEGIN { exit !(e >= 5) }'; then
    fail "took ${ELAPSED}s, expected < 5 s"
    return
  fi
  pass
}

# ---------------------------------------------------------------------------------------
# simulate: huge noise is invalid input, named by its flag.

noise_case() {
  snap_before
  tb 20 "$VMEM_BIG" simulate "$SCEN" --out_dir sim "${SIMFAST[@]}" "--$1=$2"
  expect2 "$1" || return
  if grep -qF "/start" "$L/stderr"; then
    fail "the message names /start: $(errhead)"
    return
  fi
  if awk -v e="$ELAPSED" 'BEGIN { exit !(e >= 10) }'; then
    fail "took ${ELAPSED}s to refuse it"
    return
  fi
  pass
}
case_simulate_v_std_1e308() { noise_case v_std 1e308; }
case_simulate_pose_std_1e10() { noise_case pose_std 1e10; }
case_simulate_omega_std_1e308() { noise_case omega_std 1e308; }

# ---------------------------------------------------------------------------------------
# Outputs.

# special_output_case KIND FLAG: FLAG (--out or --svg) names a KIND (dev, fifo, symlink).
special_output_case() {
  local kind=$1 flag=$2 name=o.json check=result
  if [ "$flag" = --svg ]; then name=o.svg; check=svg; fi
  local X="$C/$name"
  case "$kind" in
    dev)
      if ! mkdev "$X"; then
        skip "mknod c 1 3 failed or the node cannot be written"
        return
      fi
      tbd solve "$PROB" "$flag" "$name"
      no_signal || return
      [ "$RC" -eq 0 ] || { fail "exit $RC, expected 0; stderr: $(errhead)"; return; }
      [ -c "$X" ] || { fail "exit 0 but $name is no longer a character device ($(stat -c %F "$X" 2>&1))"; return; }
      pass
      ;;
    fifo)
      mkfifo "$X" || { skip "mkfifo failed"; return; }
      start_reader "$X" "$L/got"
      tbd solve "$PROB" "$flag" "$name"
      stop_reader
      no_signal || return
      [ "$RC" -eq 0 ] || { fail "exit $RC, expected 0; stderr: $(errhead)"; return; }
      [ -p "$X" ] || { fail "exit 0 but $name is no longer a FIFO ($(stat -c %F "$X" 2>&1))"; return; }
      got_ok "$check" "$L/got" "the reader got" || return
      pass
      ;;
    symlink)
      echo '{}' >"$C/target"
      ln -s target "$X"
      tbd solve "$PROB" "$flag" "$name"
      no_signal || return
      [ "$RC" -eq 0 ] || { fail "exit $RC, expected 0; stderr: $(errhead)"; return; }
      [ -L "$X" ] || { fail "exit 0 but $name is no longer a symbolic link ($(stat -c %F "$X" 2>&1))"; return; }
      [ "$(readlink "$X")" = target ] || { fail "the link now points to $(readlink "$X")"; return; }
      got_ok "$check" "$C/target" "the link's target holds" || return
      pass
      ;;
  esac
}
# got_ok result|svg FILE WHAT: FILE is a result JSON or an SVG.
got_ok() {
  local why
  if [ "$1" = result ]; then
    if ! why=$(result_ok "$2"); then
      fail "$3 $why ($(stat -c %s "$2") bytes)"
      return 1
    fi
  elif ! grep -q '<svg' "$2" || ! grep -q '</svg>' "$2"; then
    fail "$3 no complete SVG ($(stat -c %s "$2") bytes)"
    return 1
  fi
  return 0
}
case_out_chardev() { special_output_case dev --out; }
case_out_fifo() { special_output_case fifo --out; }
case_out_symlink() { special_output_case symlink --out; }
case_svg_chardev() { special_output_case dev --svg; }
case_svg_fifo() { special_output_case fifo --svg; }
case_svg_symlink() { special_output_case symlink --svg; }

case_out_directory() {
  mkdir "$C/o.json"
  snap_before
  tbd solve "$PROB" --out o.json
  expect2 && pass
}

case_out_is_problem_same_path() {
  cp "$PROB" "$C/p.json"
  snap_before
  tbd solve p.json --out p.json
  expect2 "p.json" && pass
}

case_out_is_problem_dotdot() {
  cp "$PROB" "$C/p.json"
  mkdir "$C/dir"
  snap_before
  tbd solve p.json --out ./dir/../p.json
  expect2 "p.json" && pass
}

# (Another path to the same file: a hard link.)
case_out_is_problem_hardlink() {
  cp "$PROB" "$C/p.json"
  ln "$C/p.json" "$C/h.json"
  snap_before
  tbd solve p.json --out h.json
  expect2 && pass
}

case_out_tmp_neighbour_untouched() {
  echo "the user's own file" >"$C/o.json.tmp"
  local sum
  sum=$(md5sum <"$C/o.json.tmp")
  tbd solve "$PROB" --out o.json
  expect0 "$C/o.json" || return
  if [ ! -f "$C/o.json.tmp" ] || [ "$(md5sum <"$C/o.json.tmp")" != "$sum" ]; then
    fail "o.json.tmp was changed or removed"
    return
  fi
  pass
}

case_out_40_concurrent() {
  local i pids=() rc bad=""
  for i in $(seq 40); do
    (cd "$C" && ulimit -v "$VMEM_BIG" && exec timeout -k 5 60 "$BIN" solve "$PROB" --out same.json) \
      >"$L/stdout$i" 2>"$L/stderr$i" </dev/null &
    pids+=($!)
  done
  for i in $(seq 40); do
    wait "${pids[$((i - 1))]}" 2>/dev/null
    rc=$?
    if [ "$rc" -ne 0 ]; then bad="$bad run $i exit $rc ($(head -c 120 "$L/stderr$i" | tr '\n' ' '));"; fi
  done
  [ -z "$bad" ] || { fail "$(echo "$bad" | cut -c1-400)"; return; }
  local why
  if ! why=$(result_ok "$C/same.json"); then
    fail "all exit 0 but same.json is $why"
    return
  fi
  local left
  left=$(find "$C" -mindepth 1 ! -name same.json -printf '%f ' | cut -c1-200)
  [ -z "$left" ] || { fail "files left beside same.json: $left"; return; }
  pass
}

case_out_with_svg_directory() {
  mkdir "$C/plot"
  snap_before
  tbd solve "$PROB" --out o.json --svg plot
  expect2 && pass
}

case_summary_svg_is_input() {
  (cd "$C" && ulimit -v "$VMEM_BIG" && exec timeout 60 "$BIN" sweep "$PROB" --grid="dt_ref=0.2,0.3" \
    --methods=teb --out in.csv) >"$L/setup.out" 2>"$L/setup.err" </dev/null
  if [ ! -s "$C/in.csv" ]; then
    fail "setup: the sweep wrote no in.csv: $(head -c 200 "$L/setup.err")"
    return
  fi
  snap_before
  tbd sweep-summary in.csv --by=dt_ref --svg=in.csv
  expect2 "in.csv" && pass
}

# ---------------------------------------------------------------------------------------
# A full disk (a file-size limit): exit 1, nothing left behind.

full_disk_simulate() {
  snap_before
  { (cd "$C" && trap '' XFSZ && ulimit -f 8 && ulimit -v "$VMEM_BIG" &&
    exec timeout -k 5 60 "$BIN" simulate "$SCEN" --out_dir sim --planners=teb --max_time=10) \
    >"$L/stdout" 2>"$L/stderr" </dev/null; } 2>/dev/null
  RC=$?
  no_signal || return
  [ "$RC" -eq 1 ] || { fail "exit $RC, expected 1; stderr: $(errhead)"; return; }
  unchanged && pass
}
case_full_disk_simulate_new_dir() { full_disk_simulate; }
case_full_disk_simulate_existing_dir() {
  mkdir "$C/sim"
  full_disk_simulate
}

case_full_disk_solve() {
  snap_before
  { (cd "$C" && trap '' XFSZ && ulimit -f 2 && ulimit -v "$VMEM_BIG" &&
    exec timeout -k 5 60 "$BIN" solve "$PROB" --out o.json) \
    >"$L/stdout" 2>"$L/stderr" </dev/null; } 2>/dev/null
  RC=$?
  no_signal || return
  [ "$RC" -eq 1 ] || { fail "exit $RC, expected 1; stderr: $(errhead)"; return; }
  unchanged && pass
}

# ---------------------------------------------------------------------------------------
# Sweeps.

SMALL_GRID=(--grid="dt_ref=0.2,0.3" --methods=teb)

case_sweep_out_directory() {
  mkdir "$C/out.csv"
  snap_before
  tbd sweep "$PROB" "${SMALL_GRID[@]}" --out out.csv
  expect2 && pass
}

case_sweep_out_chardev() {
  if ! mkdev "$C/out.csv"; then
    skip "mknod c 1 3 failed or the node cannot be written"
    return
  fi
  snap_before
  tbd sweep "$PROB" "${SMALL_GRID[@]}" --out out.csv
  expect2 || return
  [ -c "$C/out.csv" ] || { fail "out.csv is no longer a character device"; return; }
  pass
}

case_sweep_threads_100000() {
  tbd sweep "$PROB" "${SMALL_GRID[@]}" --threads=100000 --out out.csv
  no_signal || return
  [ "$RC" -eq 0 ] || { fail "exit $RC, expected 0; stderr: $(errhead)"; return; }
  local n
  n=$(sed -n 's/.* to run on \([0-9][0-9]*\) threads.*/\1/p' "$L/stderr" | head -1)
  [ -n "$n" ] || { fail "no '... to run on N threads' line on stderr: $(errhead)"; return; }
  [ "$n" -le "$NPROC" ] || { fail "runs on $n threads, nproc is $NPROC"; return; }
  pass
}

case_threads_minus_1_same_message() {
  snap_before
  tbd sweep "$PROB" "${SMALL_GRID[@]}" --threads=-1 --out out.csv
  expect2 "threads" || return
  local sweep_msg
  sweep_msg=$(sed 's/^.*threads/threads/' "$L/stderr")
  tbd simulate "$SCEN" --out_dir sim "${SIMFAST[@]}" --threads=-1
  expect2 "threads" || return
  local sim_msg
  sim_msg=$(sed 's/^.*threads/threads/' "$L/stderr")
  [ "$sweep_msg" = "$sim_msg" ] || {
    fail "different wording: sweep '$sweep_msg', simulate '$sim_msg'"
    return
  }
  pass
}

case_sweep_two_at_once_lock() {
  local grid="dt_ref=0.2:0.005:0.4;weight_kinematics_nh=100:100:4000" a b rca rcb
  (cd "$C" && ulimit -v "$VMEM_BIG" && exec timeout -k 5 60 "$BIN" sweep "$PROB" --grid="$grid" \
    --threads=1 --out s.csv) >"$L/a.out" 2>"$L/a.err" </dev/null &
  a=$!
  (cd "$C" && ulimit -v "$VMEM_BIG" && exec timeout -k 5 60 "$BIN" sweep "$PROB" --grid="$grid" \
    --threads=1 --out s.csv) >"$L/b.out" 2>"$L/b.err" </dev/null &
  b=$!
  wait "$a" 2>/dev/null
  rca=$?
  wait "$b" 2>/dev/null
  rcb=$?
  if [ "$rca" -ge 124 ] || [ "$rcb" -ge 124 ]; then
    fail "killed or timed out (exit $rca and $rcb)"
    return
  fi
  local loser="" csv
  if [ "$rca" -eq 0 ] && [ "$rcb" -eq 2 ]; then
    loser="$L/b.err"
  elif [ "$rca" -eq 2 ] && [ "$rcb" -eq 0 ]; then
    loser="$L/a.err"
  fi
  csv=$(csv_one_header_no_duplicates "$C/s.csv")
  if [ -z "$loser" ]; then
    fail "exit codes $rca and $rcb, expected 0 and 2 (the CSV: ${csv:-one header, no duplicated rows})"
    return
  fi
  if ! grep -qiE 'lock|in use' "$loser"; then
    fail "the refused sweep's message says neither 'lock' nor 'in use': $(head -c 200 "$loser")"
    return
  fi
  [ -z "$csv" ] || { fail "$csv"; return; }
  pass
}

# Prints what is wrong with a sweep CSV (nothing when it has exactly one header line, at
# the top, and no job twice).
csv_one_header_no_duplicates() {
  python3 - "$1" <<'EOF'
import os, sys
if not os.path.isfile(sys.argv[1]):
    print("no CSV"); sys.exit(1)
lines = open(sys.argv[1]).read().splitlines()
headers = [i for i, l in enumerate(lines) if l.startswith("job,")]
if headers != [0]:
    print("header lines at %s" % headers[:5]); sys.exit(1)
jobs = [l.split(",")[0] for l in lines[1:]]
keys = [l.split(",")[1] for l in lines[1:] if "," in l]
if len(set(jobs)) != len(jobs) or len(set(keys)) != len(keys):
    print("duplicated job rows (%d rows, %d distinct jobs)" % (len(jobs), len(set(jobs)))); sys.exit(1)
EOF
}

# ---------------------------------------------------------------------------------------

CASES=(
  problem_devzero summary_devzero map_yaml_image_devzero map_yaml_is_devzero
  coord_point_obstacle_1e155 coord_goal_1e7 coord_goal_1e9
  map_resolution_1e300 map_resolution_1e200
  many_point_obstacles_1e6 initial_path_1e5 footprint_polygon_1e6
  polygon_obstacle_1e6_vertices deep_json_problem deep_jsonl_summary duplicate_keys
  nul_and_garbage_after_json
  pgm_p2_valid_control pgm_p2_non_numeric pgm_p2_negative pgm_p2_above_maxval
  map_yaml_directory_solve map_yaml_directory_simulate map_yaml_directory_sweep
  method_50mb
  zero_weights_teb zero_weights_teb_vs dt_ref_0_01 dt_ref_1e_3_max_samples_100 dt_ref_1e_6
  far_goal_time_budget
  simulate_v_std_1e308 simulate_pose_std_1e10 simulate_omega_std_1e308
  out_chardev out_fifo out_symlink out_directory
  out_is_problem_same_path out_is_problem_dotdot out_is_problem_hardlink
  out_tmp_neighbour_untouched out_40_concurrent out_with_svg_directory
  summary_svg_is_input svg_chardev svg_fifo svg_symlink
  full_disk_simulate_new_dir full_disk_simulate_existing_dir full_disk_solve
  sweep_out_directory sweep_out_chardev sweep_threads_100000
  threads_minus_1_same_message sweep_two_at_once_lock
)

selected() {
  [ ${#FILTERS[@]} -eq 0 ] && return 0
  local f
  for f in "${FILTERS[@]}"; do
    case "$1" in *"$f"*) return 0 ;; esac
  done
  return 1
}

for CASE in "${CASES[@]}"; do
  selected "$CASE" || continue
  C="$T/$CASE"
  L="$T/$CASE.log"
  mkdir -p "$C" "$L"
  snap_before
  "case_$CASE"
  rm -rf "$C" "$L" # big generated inputs go as soon as their case is done
done

echo "hardening: $PASSED passed, $FAILED failed"
[ "$FAILED" -eq 0 ]
