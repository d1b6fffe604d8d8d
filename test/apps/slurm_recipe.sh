#!/usr/bin/env bash
# docs/sweeps.md's Slurm recipe on a real one-node cluster: starts munged, slurmctld and slurmd
# (Debian's munge and slurm-wlm) on this machine with a generated slurm.conf, all state in a
# temporary folder and on free ports; submits the recipe's array job as the docs write it
# (sweep.sbatch and the CI commands, both extracted from docs/sweeps.md) with sbatch --wait;
# checks that the merged shards hold exactly the rows of a single-process sweep (every column
# but the wall-clock solve time); stops the daemons it started and removes the folder.
# Exits 77 (ctest: skipped) when the Slurm or MUNGE programs are missing or when not run as
# root (slurmd refuses to run as another user).
# Usage: slurm_recipe.sh TEBVS_BINARY
set -euo pipefail
tebvs=$(realpath "$1")
src=$(cd "$(dirname "$0")/../.." && pwd)
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIPPED: the Slurm test needs root (slurmd runs only as root); run ctest as root"
  exit 77
fi
export PATH="$PATH:/usr/sbin:/sbin"  # munged, slurmctld, slurmd live there
for p in munged mungekey slurmctld slurmd sbatch sinfo squeue scancel python3; do
  if ! command -v "$p" >/dev/null; then
    echo "SKIPPED: $p not found: the Slurm test needs Debian's slurm-wlm and munge" \
      "(apt-get install slurm-wlm munge; .ci/run installs them)"
    exit 77
  fi
done
work=$(mktemp -d "${TMPDIR:-/tmp}/tebvs_slurm.XXXXXX")
pids=()
cleanup() {
  # This cluster's jobs first (a timed-out sbatch --wait leaves its tasks running; with
  # proctrack/linuxproc stopping slurmd does not end them), then the daemons this script
  # started, by their process ids (SIGKILL after 10 s), then the folder.
  if [ -n "${SLURM_CONF:-}" ] && [ "${#pids[@]}" -ge 3 ]; then
    timeout 10 scancel --full --signal=KILL --user="$(id -un)" 2>/dev/null || true
    for ((i = 0; i < 50; ++i)); do
      [ -z "$(timeout 5 squeue -h 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for ((i = 0; i < 50; ++i)); do
    alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ "$alive" = 0 ] && break
    sleep 0.2
  done
  for pid in "${pids[@]}"; do kill -9 "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM  # ctest's timeout: run the cleanup too
fail() {
  echo "slurm recipe: $*" >&2
  for log in "$work"/*.log; do
    [ -f "$log" ] && { echo "--- $log" >&2; tail -n 30 "$log" >&2; }
  done
  exit 1
}
# Polls `cond` (a command) every 0.2 s for up to $2 seconds.
wait_for() {
  local i
  for ((i = 0; i < $2 * 5; ++i)); do
    if eval "$1" >/dev/null 2>&1; then return 0; fi
    sleep 0.2
  done
  return 1
}

# --- MUNGE: a key of its own and a socket in the folder ---
mkdir -m 755 "$work/munge"
mungekey --create --keyfile="$work/munge/munge.key"
munged --foreground --force --key-file="$work/munge/munge.key" \
  --socket="$work/munge/munge.socket" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/munged.log" --seed-file="$work/munge/munged.seed" >>"$work/munged.log" 2>&1 &
pids+=($!)
wait_for "test -S '$work/munge/munge.socket'" 20 || fail "munged did not start"

# --- Slurm: controller and one node (this host) on free local ports ---
read -r ctld_port node_port < <(python3 -c '
import socket
ss = [socket.socket() for _ in range(2)]
for s in ss: s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in ss])')
host=$(hostname -s)
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<EOF
ClusterName=tebvs-ci
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$node_port
SlurmUser=$(id -un)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
# The recipe asks for 4 CPUs per task; the node offers 8 whatever the machine has.
SlurmdParameters=config_overrides
NodeName=$host NodeAddr=127.0.0.1 CPUs=8 RealMemory=1000 State=UNKNOWN
PartitionName=ci Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"
slurmctld -D -f "$SLURM_CONF" >>"$work/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -N "$host" -f "$SLURM_CONF" >>"$work/slurmd.log" 2>&1 &
pids+=($!)
wait_for "sinfo -h -o %T | grep -qx idle" 60 || fail "the node did not come up idle"

# --- the recipe, as docs/sweeps.md writes it ---
mkdir "$work/run" "$work/run/build"
ln -s "$src/examples" "$work/run/examples"
ln -s "$tebvs" "$work/run/build/tebvs"
python3 - "$src/docs/sweeps.md" "$work/run" <<'PY'
import re, sys
doc, run = sys.argv[1], sys.argv[2]
blocks = re.findall(r"```sh\n(.*?)```", open(doc).read(), re.S)
sbatch = [b for b in blocks if b.startswith("#!/bin/bash") and "#SBATCH" in b]
ci = [b for b in blocks if b.startswith("# CI (test/apps/slurm_recipe.sh)")]
assert len(sbatch) == 1 and len(ci) == 1, "docs/sweeps.md: one sweep.sbatch, one CI block"
open(run + "/sweep.sbatch", "w").write(sbatch[0])
open(run + "/ci.sh", "w").write(ci[0])
PY
start=$(date +%s)
(cd "$work/run" && timeout 200 bash -euo pipefail ci.sh > summary.md) ||
  fail "the recipe failed: $(cat "$work"/run/slurm-*.out 2>/dev/null | tail -n 20)"
echo "slurm recipe: sbatch --wait and the summary took $(($(date +%s) - start)) s"

# --- the same sweep in one process ---
(cd "$work/run" && timeout 60 ./build/tebvs sweep examples/straight.json examples/paper_case.json \
  examples/obstacles.json --grid="dt_ref=0.2,0.3,0.4" --threads=1 --out one.csv 2>/dev/null)
python3 - "$work/run" <<'PY'
import csv, glob, sys
run = sys.argv[1]
def rows(paths):
    out = []
    for p in paths:
        with open(p) as f:
            for row in csv.DictReader(f):
                row.pop("solve_time_ms")
                out.append(row)
    return sorted(out, key=lambda r: int(r["job"]))
shards = sorted(glob.glob(run + "/sweep_*.csv"))
assert len(shards) == 3, shards
merged, one = rows(shards), rows([run + "/one.csv"])
assert len(one) == 18, len(one)
for a, b in zip(merged, one):
    assert a == b, "row %s differs:\n%s\n%s" % (b["job"], a, b)
assert len(merged) == len(one), (len(merged), len(one))
summary = open(run + "/summary.md").read()
assert "| teb |" in summary and "| teb_vs |" in summary, summary
print("slurm recipe: 3 array tasks, %d rows, row for row the single-process sweep" % len(one))
PY
