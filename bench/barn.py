#!/usr/bin/env python3
"""Runs BARN worlds in closed loop with DWA, classic TEB and TEB-VS and prints the table.

usage: python3 bench/barn.py [--build BUILD_DIR] [--out OUT_DIR] [--jobs N] [--seeds N]
                             [--planners dwa,teb,teb_vs] [--no_global_path] [WORLD.json | K ...]

Without worlds: all of ../shared/datasets/barn/. A world is a scenario file or a BARN index K.
Each world runs `tebvs simulate` into OUT_DIR/barn_K/ (report.json, report.md, traces, plots)
and gets OUT_DIR/barn_K.csv, one row per planner; OUT_DIR/summary.csv holds every row. Prints
one row per planner: success, collision and timeout rate, mean time to goal over the successful
runs, mean and p95 planning time per cycle (pooled over every cycle of every world), and BARN's
score (success * t_opt / clip(t, 2 t_opt, 8 t_opt), t_opt = path length / 2 m/s, as in
the-barn-challenge at bf5a226). Worlds run in parallel (--jobs, default 2), each planner in its
own process, so planning times are measured on a loaded machine: compare them within one run.
With --no_global_path each world runs without its A* global path (a copy of the scenario without
`global_path`, written to OUT_DIR/scenarios/): every cycle the local goal is the world's goal
itself (docs/simulation.md, "The local goal"), so a planner finds its own way through the
obstacles; t_opt (the score) still comes from the world's global path.
"""
import argparse
import csv
import glob
import json
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
BARN = os.path.normpath(os.path.join(HERE, "..", "..", "shared", "datasets", "barn"))
FIELDS = ["world", "planner", "runs", "success_rate", "collision_rate", "timeout_rate",
          "mean_time_to_goal", "mean_end_position_error", "mean_path_length", "min_clearance",
          "plan_ms_mean", "plan_ms_p95", "plan_ms_max", "cycles", "failed_plans", "score"]


def path_length(points):
    return sum(math.dist(a, b) for a, b in zip(points, points[1:]))


def open_output(path):
    """Opens an output file for writing; refuses a path that is a link or not a regular file
    (barn.py writes only its own outputs, never through a link or onto a device)."""
    if os.path.islink(path) or (os.path.lexists(path) and not os.path.isfile(path)):
        sys.exit(f"barn.py: {path}: exists and is not a regular file; not written")
    return open(path, "w", newline="")


def absolute_refs(scenario, base):
    """The scenario with its relative file references ("ros_params", "map": {"yaml"}) made
    absolute against `base`, so that a copy elsewhere reads the same files."""
    def fix(ref):
        return ref if os.path.isabs(ref) else os.path.abspath(os.path.join(base, ref))
    out = json.loads(json.dumps(scenario))
    for doc in (out, out.get("problem", {})):
        if isinstance(doc.get("ros_params"), str):
            doc["ros_params"] = fix(doc["ros_params"])
        m = doc.get("map")
        if isinstance(m, dict) and isinstance(m.get("yaml"), str):
            m["yaml"] = fix(m["yaml"])
    return out


def run_world(args, path):
    name = os.path.splitext(os.path.basename(path))[0]
    out_dir = os.path.join(args.out, name)
    scenario = json.load(open(path))
    run_path = path
    if args.no_global_path:
        run_path = os.path.join(args.out, "scenarios", name + ".json")
        stripped = {k: v for k, v in scenario.items() if k != "global_path"}
        with open_output(run_path) as f:
            json.dump(absolute_refs(stripped, os.path.dirname(os.path.abspath(path))), f)
    # BARN counts a run as reached when the robot arrives within the tolerance, moving or
    # not (the-barn-challenge); tebvs simulate's goal test also asks it to be stopped
    # (teb_local_planner's trans_stopped_vel, theta_stopped_vel): lifted here, --extra may
    # set them again.
    arrival = ["--trans_stopped_vel=1e9", "--theta_stopped_vel=1e9"]
    cmd = [os.path.join(args.build, "tebvs"), "simulate", run_path, "--out_dir", out_dir,
           f"--seeds={args.seeds}", f"--planners={args.planners}"] + arrival + args.extra
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"barn.py: {' '.join(cmd)} failed ({p.returncode}): {p.stderr.strip()}")
    report = json.load(open(os.path.join(out_dir, "report.json")))
    t_opt = path_length(scenario.get("global_path", [])) / 2.0
    rows = []
    for planner, entry in report["planners"].items():
        s = entry["summary"]
        scores = []
        for r in entry["runs"]:
            if r["outcome"] == "reached" and t_opt > 0:
                scores.append(t_opt / min(max(r["time"], 2 * t_opt), 8 * t_opt))
            else:
                scores.append(0.0)
        rows.append({
            "world": name, "planner": planner, "runs": s["runs"],
            "success_rate": s["success_rate"], "collision_rate": s["collision_rate"],
            "timeout_rate": s["timeout_rate"], "mean_time_to_goal": s["mean_time_to_goal"],
            "mean_end_position_error": s["mean_end_position_error"],
            "mean_path_length": s["mean_path_length"], "min_clearance": s["min_clearance"],
            "plan_ms_mean": s["planning_ms"]["mean"], "plan_ms_p95": s["planning_ms"]["p95"],
            "plan_ms_max": s["planning_ms"]["max"], "cycles": s["cycles"],
            "failed_plans": s["failed_plans"], "score": sum(scores) / len(scores)})
    with open_output(os.path.join(args.out, name + ".csv")) as f:
        w = csv.DictWriter(f, FIELDS)
        w.writeheader()
        w.writerows(rows)
    print(f"barn.py: {name}: " + ", ".join(
        f"{r['planner']} {'ok' if r['success_rate'] == 1 else 'FAIL'}" for r in rows),
        file=sys.stderr, flush=True)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("worlds", nargs="*")
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default="build/barn")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seeds", type=int, default=1)
    ap.add_argument("--planners", default="dwa,teb,teb_vs")
    ap.add_argument("--extra", action="append", default=[],
                    help="a further tebvs flag, e.g. --extra=--max_solve_time=0.005")
    ap.add_argument("--no_global_path", action="store_true",
                    help="run each world without its global path (local goal: the goal)")
    args = ap.parse_args()
    worlds = []
    for w in args.worlds or sorted(glob.glob(os.path.join(BARN, "barn_*.json")),
                                   key=lambda p: int(p.rsplit("_", 1)[1].split(".")[0])):
        worlds.append(os.path.join(BARN, f"barn_{w}.json") if w.isdigit() else w)
    names = [os.path.splitext(os.path.basename(w))[0] for w in worlds]
    if len(set(names)) != len(names):
        sys.exit("barn.py: two worlds share a file name; their outputs would collide")
    os.makedirs(args.out, exist_ok=True)
    if args.no_global_path:
        os.makedirs(os.path.join(args.out, "scenarios"), exist_ok=True)
    with ThreadPoolExecutor(args.jobs) as pool:
        per_world = list(pool.map(lambda p: run_world(args, p), worlds))
    rows = [r for rs in per_world for r in rs]
    with open_output(os.path.join(args.out, "summary.csv")) as f:
        w = csv.DictWriter(f, FIELDS)
        w.writeheader()
        w.writerows(rows)

    print(f"{len(worlds)} BARN worlds x {args.seeds} seed(s), one run of bench/barn.py"
          + (", without their global path" if args.no_global_path else "") + "\n")
    print("| planner | success | collision | timeout | mean time to goal [s] | "
          "planning per cycle mean / p95 [ms] | score |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for planner in args.planners.split(","):
        mine = [r for r in rows if r["planner"] == planner]
        if not mine:
            continue
        n = sum(r["runs"] for r in mine)
        rate = lambda k: sum(r[k] * r["runs"] for r in mine) / n
        reached = [(r["mean_time_to_goal"], r["success_rate"] * r["runs"]) for r in mine
                   if r["mean_time_to_goal"] is not None]
        t = sum(a * b for a, b in reached) / max(1e-9, sum(b for _, b in reached))
        cycles = sum(r["cycles"] for r in mine)
        plan_mean = sum(r["plan_ms_mean"] * r["cycles"] for r in mine) / max(1, cycles)
        plan_p95 = sorted(r["plan_ms_p95"] for r in mine)[len(mine) // 2]
        print(f"| {planner} | {rate('success_rate'):.2f} | {rate('collision_rate'):.2f} | "
              f"{rate('timeout_rate'):.2f} | {t:.2f} | {plan_mean:.2f} / {plan_p95:.2f} | "
              f"{rate('score'):.4f} |")
    print("\np95: the median over worlds of each world's p95.")


if __name__ == "__main__":
    main()
