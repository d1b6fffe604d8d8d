#!/usr/bin/env bash
# The GNU parallel recipe of docs/sweeps.md, run locally: 3 shards on 2 job slots, then the
# shards merged. Checks that the shards together hold exactly the rows of a single run (every
# column but the wall-clock solve time). Usage: parallel_recipe.sh TEBVS_BINARY WORK_DIR
set -euo pipefail
tebvs=$1
work=$2
cd "$(dirname "$0")/../.."
rm -rf "$work"
mkdir -p "$work"
grid='dt_ref=0.25,0.35;weight_kinematics_nh=500,1000'
# --- the recipe (docs/sweeps.md) ---
parallel --will-cite -j2 "$tebvs" sweep 'examples/straight.json' 'examples/omni.json' \
  --grid="'$grid'" --threads=1 --shard={}/3 --out "$work/shard_{}.csv" ::: 0 1 2
"$tebvs" sweep-summary "$work"/shard_*.csv --by=dt_ref > "$work/summary.md"
# --- the same sweep in one process ---
"$tebvs" sweep examples/straight.json examples/omni.json --grid="$grid" --out "$work/one.csv" \
  2>/dev/null
python3 - "$work" <<'PY'
import csv, glob, sys
work = sys.argv[1]
def rows(paths):
    out = []
    for p in paths:
        with open(p) as f:
            r = list(csv.DictReader(f))
        for row in r:
            row.pop("solve_time_ms")
            out.append(tuple(sorted(row.items())))
    return sorted(out)
shards = rows(sorted(glob.glob(work + "/shard_*.csv")))
one = rows([work + "/one.csv"])
assert len(one) == 16, len(one)
assert shards == one, "the shards do not hold the single run's rows"
summary = open(work + "/summary.md").read()
assert "| teb |" in summary and "| teb_vs |" in summary, summary
print("parallel recipe: 3 shards, %d rows, same as one run" % len(one))
PY
