#!/usr/bin/env python3
"""Runs bench/teb_bench and prints tebvs against teb_local_planner (../shared/bench/README.md).

usage: python3 bench/compare.py [BUILD_DIR] [--min_time SECONDS]
       python3 bench/compare.py [BUILD_DIR] --reference [--reps N] [--warm K] [--baseline OLD_DIR [--rounds R]]
All ratios come from one run on one machine; the machine is shared, so rerun before quoting.

--reference: issue 17's table from one run. Runs ../shared/bench/teb_local_planner_bench and
`tebvs bench` (both methods) on ../shared/bench/reference_{A,B,C}.json in the same minutes, cold
and warm medians, and prints the ratios tebvs / teb_local_planner with the worst excesses.
--baseline OLD_DIR (a copy of an earlier build folder, `cp -a build OLD_DIR`): old and new builds
interleaved with teb_local_planner in one run of R rounds (default 2), side by side in the table.
"""
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def reference_table(build, reps, warm, baseline=None, rounds=2):
    """Runs both instruments in turn and prints the comparison of their medians.

    With `baseline` (another build folder, e.g. a `cp -a` copy of the build before a change), the
    run is interleaved in `rounds` rounds: teb_local_planner, then per method baseline and build
    (build first in every other round); each figure is the median of the rounds' medians."""
    shared = "../shared/bench"
    tlp = os.path.join(shared, "teb_local_planner_bench")
    builds = [("", build)] if baseline is None else [("old ", baseline), ("new ", build)]
    runs = {}
    with tempfile.TemporaryDirectory(prefix="tebvs_compare_") as tmp:
        def run_reference(k):
            out = os.path.join(tmp, f"ref{k}")
            subprocess.run([tlp, "--reps", str(reps), "--warm", str(warm), "--scenarios", "ABC",
                            "--out", out], check=True, capture_output=True)
            for r in read_csv(os.path.join(out, "summary.csv")):
                runs.setdefault(("tlp", r["scenario"], r["stage"]), []).append(r)

        def run_tebvs(tag, folder, method, k):
            out = os.path.join(tmp, f"{tag.strip() or 'x'}{method}{k}.csv")
            # A copied build folder's binary must load its own library: its RUNPATH names the
            # folder it was built in.
            env = dict(os.environ, LD_LIBRARY_PATH=os.path.abspath(folder))
            subprocess.run([f"{folder}/tebvs", "bench"] +
                           [os.path.join(shared, f"reference_{x}.json") for x in "ABC"] +
                           [f"--method={method}", f"--reps={reps}", f"--warm={warm}", f"--out={out}"],
                           check=True, capture_output=True, env=env)
            for r in read_csv(out):
                runs.setdefault((tag + method, r["scenario"][-1], r["stage"]), []).append(r)

        for k in range(rounds if baseline is not None else 1):
            run_reference(k)
            for method in ("teb", "teb_vs"):
                for tag, folder in (builds if k % 2 == 0 else reversed(builds)):
                    run_tebvs(tag, folder, method, k)
    f = lambda key: statistics.median(float(r["t_median_ms"]) for r in runs[key])
    excess = lambda key: max(float(runs[key][0][k]) for k in (
        "max_vel_viol", "max_vel_back_viol", "max_theta_viol", "max_acc_viol", "max_theta_acc_viol"))
    print(f"Medians of {reps} plans (warm: the {warm}th call of a fresh planner), one run, in-process"
          + (f" (old and new interleaved in {rounds} rounds; each the median of the rounds' medians):"
             if baseline else ":"))
    head = ["problem", "teb_local_planner cold / warm [ms]"]
    for method in ("TEB", "TEB-VS"):
        for tag, _ in builds:
            head += [f"tebvs {tag}{method} cold / warm", "ratio"]
    head.append("worst excess teb_local_planner / TEB / TEB-VS (cold)")
    print("| " + " | ".join(head) + " |")
    print("|" + " --- |" * len(head))
    for x in "ABC":
        rc, rw = f(("tlp", x, "cold")), f(("tlp", x, "warm"))
        cells = [f"reference_{x}", f"{rc:.2f} / {rw:.2f}"]
        for method in ("teb", "teb_vs"):
            for tag, _ in builds:
                oc, ow = f((tag + method, x, "cold")), f((tag + method, x, "warm"))
                cells += [f"{oc:.2f} / {ow:.2f}", f"{oc / rc:.2f} / {ow / rw:.2f}"]
        last = builds[-1][0]
        cells.append(f"{excess(('tlp', x, 'cold')):.3f} / {excess((last + 'teb', x, 'cold')):.3f} / "
                     f"{excess((last + 'teb_vs', x, 'cold')):.3f}")
        print("| " + " | ".join(cells) + " |")
    print("(issue 17's goal: ratio <= 0.2 for TEB, <= 0.5 for TEB-VS)")


build = "build"
min_time = "0.5"
args = sys.argv[1:]
if args and not args[0].startswith("--"):
    build = args.pop(0)
if "--min_time" in args:
    min_time = args[args.index("--min_time") + 1]
if "--reference" in args:
    value = lambda flag, default: args[args.index(flag) + 1] if flag in args else default
    reference_table(build, int(value("--reps", 100)), int(value("--warm", 10)),
                    value("--baseline", None), int(value("--rounds", 2)))
    sys.exit(0)

out = subprocess.run([f"{build}/bench/teb_bench", f"--benchmark_min_time={min_time}",
                      "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout
rows = {b["name"]: b for b in json.loads(out)["benchmarks"]}

def ms(name):
    b = rows[name]
    scale = {"ms": 1.0, "us": 1e-3, "ns": 1e-6}[b["time_unit"]]
    return b["real_time"] * scale

# teb_local_planner 0.9.1 (g2o, CSparse) per plan() on reference_A, median of 100.
TEB = {"cold": 6.0, "warm": 5.0, "poses": 56, "velocity": 0.17, "acceleration": 0.17}

print("reference_A (paper manoeuvre, no obstacles), one plan:")
print(f"| planner | cold [ms] | warm [ms] | poses | velocity excess [m/s] | acceleration excess [m/s^2] |")
print(f"| --- | --- | --- | --- | --- | --- |")
c, w = rows["BM_ReferenceA_Cold"], rows["BM_ReferenceA_Warm"]
print(f"| tebvs teb (banded LM) | {ms('BM_ReferenceA_Cold'):.2f} | {ms('BM_ReferenceA_Warm'):.2f} | "
      f"{c['poses']:.0f} | {c['velocity_excess']:.3f} | {c['acceleration_excess']:.3f} |")
if "BM_ReferenceA_Cold_CeresSparse" in rows:
    b = rows["BM_ReferenceA_Cold_CeresSparse"]
    print(f"| tebvs teb (ceres::Solve, sparse Cholesky, dt manifold) | "
          f"{ms('BM_ReferenceA_Cold_CeresSparse'):.2f} | - | "
          f"{b['poses']:.0f} | {b['velocity_excess']:.3f} | {b['acceleration_excess']:.3f} |")
if "BM_ReferenceA_Cold_DtBounds" in rows:
    b = rows["BM_ReferenceA_Cold_DtBounds"]
    print(f"| tebvs teb (ceres::Solve, dt bounds) | {ms('BM_ReferenceA_Cold_DtBounds'):.2f} | - | "
          f"{b['poses']:.0f} | {b['velocity_excess']:.3f} | {b['acceleration_excess']:.3f} |")
print(f"| teb_local_planner 0.9.1 | {TEB['cold']:.1f} | {TEB['warm']:.1f} | {TEB['poses']} | "
      f"{TEB['velocity']:.2f} | {TEB['acceleration']:.2f} |")
print(f"\nspeed-up over teb_local_planner: cold {TEB['cold'] / ms('BM_ReferenceA_Cold'):.1f}x, "
      f"warm {TEB['warm'] / ms('BM_ReferenceA_Warm'):.1f}x")

print("\nTEB-VS against classic TEB, one cold plan each, same run:")
print("| problem | TEB [ms] | TEB-VS [ms] | ratio | velocity excess TEB / TEB-VS | acceleration excess TEB / TEB-VS | ADMM iterations |")
print("| --- | --- | --- | --- | --- | --- | --- |")
pairs = [("reference_A", "BM_ReferenceA_Cold", "BM_ReferenceA_TebVs")]
pairs += [(f"straight, {n} poses", f"BM_PlanCold/{n}", f"BM_PlanCold_TebVs/{n}") for n in (20, 50, 100, 200, 400)]
for label, a, b in pairs:
    if a in rows and b in rows:
        ra, rb = rows[a], rows[b]
        print(f"| {label} | {ms(a):.2f} | {ms(b):.2f} | {ms(b) / ms(a):.1f}x | "
              f"{ra['velocity_excess']:.3f} / {rb['velocity_excess']:.1e} | "
              f"{ra['acceleration_excess']:.3f} / {rb['acceleration_excess']:.1e} | "
              f"{rb['admm_iterations']:.0f} |")

print("\nTEB-VS against classic TEB on the examples and BARN worlds (global path as initial_path),")
print("one cold plan each, same run; limit excess: the largest of velocity, angular velocity,")
print("acceleration, angular acceleration, turning radius and clearance:")
print("| problem | TEB [ms] | TEB-VS [ms] | ratio | limit excess TEB / TEB-VS | kinematics TEB / TEB-VS |")
print("| --- | --- | --- | --- | --- | --- |")
ratios = []
for name in [n[len("BM_Method/teb/"):] for n in rows if n.startswith("BM_Method/teb/")]:
    a, b = f"BM_Method/teb/{name}", f"BM_Method/teb_vs/{name}"
    if b not in rows:
        continue
    ra, rb = rows[a], rows[b]
    ratios.append(ms(b) / ms(a))
    print(f"| {name} | {ms(a):.2f} | {ms(b):.2f} | {ms(b) / ms(a):.2f}x | "
          f"{ra['limit_excess']:.3f} / {rb['limit_excess']:.1e} | "
          f"{ra['kinematics_excess']:.1e} / {rb['kinematics_excess']:.1e} |")
if ratios:
    print(f"ratio: mean {sum(ratios) / len(ratios):.2f}x, largest {max(ratios):.2f}x")

print("\nScaling with band length (straight drive), one plan [ms]:")
print("| poses | cold | warm | cold, ceres::Solve sparse | cold, ceres::Solve + dt bounds | cold, ceres::Solve dense QR | cold ms per pose |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for n in (20, 50, 100, 200, 400):
    cold = f"BM_PlanCold/{n}"
    if cold not in rows:
        continue
    def opt(name):
        return f"{ms(name):.2f}" if name in rows else "-"
    print(f"| {rows[cold]['poses']:.0f} | {ms(cold):.2f} | {ms(f'BM_PlanWarm/{n}'):.2f} | "
          f"{opt(f'BM_PlanCold_CeresSparse/{n}')} | {opt(f'BM_PlanCold_DtBounds/{n}')} | "
          f"{opt(f'BM_PlanCold_DenseQR/{n}')} | {ms(cold) / rows[cold]['poses']:.4f} |")

# Obstacles (bench/collision_bench).
out = subprocess.run([f"{build}/bench/collision_bench", f"--benchmark_min_time={min_time}",
                      "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout
rows = {b["name"]: b for b in json.loads(out)["benchmarks"]}
TEB_REF = {"BM_ReferenceB": (6.5, 0.24, 0.21), "BM_ReferenceC": (6.0, 0.16, 0.18)}
print("\nReference problems with obstacles, one cold plan:")
print("| problem | tebvs [ms] | teb_local_planner [ms] | velocity excess tebvs / teb | acceleration excess tebvs / teb | min clearance [m] |")
print("| --- | --- | --- | --- | --- | --- |")
for name, (t, v, a) in TEB_REF.items():
    b = rows[name]
    print(f"| {name[3:]} | {ms(name):.2f} | {t:.1f} | {b['velocity_excess']:.3f} / {v:.2f} | "
          f"{b['acceleration_excess']:.3f} / {a:.2f} | {b['min_clearance']:.3f} |")
print("\nSolve time against obstacle count (reference_A's manoeuvre, random points 0.6 m off the line):")
print("| point obstacles | plan [ms] | ratio to no obstacles |")
print("| --- | --- | --- |")
base = ms("BM_PlanPointObstacles/0")
for n in (0, 10, 100, 1000):
    print(f"| {n} | {ms(f'BM_PlanPointObstacles/{n}'):.2f} | {ms(f'BM_PlanPointObstacles/{n}') / base:.2f} |")
for name, what in (("BM_Barn0", "BARN world 0 (116 circles, global path)"),
                   ("BM_MrpbOffice", "MRPB office01add map (read once; boxed every plan by a fresh planner)"),
                   ("BM_SceneBuild_MrpbOffice", "building the MRPB office scene alone")):
    print(f"| {what} | {ms(name):.2f} | |")
print("\nOne exact signed-distance query, footprint vs a box obstacle:")
print("| footprint | ns |")
print("| --- | --- |")
for k in range(5):
    b = rows[f"BM_DistanceQuery/{k}"]
    print(f"| {b['label'].split(' vs')[0]} | {ms(f'BM_DistanceQuery/{k}') * 1e6:.0f} |")
