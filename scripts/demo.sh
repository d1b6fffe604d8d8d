#!/usr/bin/env bash
# Installs the dependencies, builds tebvs (Release) and plans the embedded demo problem: the
# paper's rotate-then-drive manoeuvre. Prints the result JSON and a one-line summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DTEBVS_BUILD_TESTS=OFF -DTEBVS_BUILD_BENCH=OFF >/dev/null
cmake --build build --target tebvs_app
./build/tebvs solve --out build/demo_result.json
python3 - build/demo_result.json <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"status {r['status']}, {r['stats']['poses']} poses, duration {r['duration']:.2f} s, "
      f"solve {r['stats']['solve_time_ms']:.2f} ms; first command v={r['command']['v']:.3f} m/s "
      f"omega={r['command']['omega']:.3f} rad/s")
print("   t      x      y   theta      v  omega")
rows = r["trajectory"][::6]
if rows[-1] is not r["trajectory"][-1]:
    rows.append(r["trajectory"][-1])
for p in rows:
    print(f"{p['t']:5.2f} {p['x']:6.3f} {p['y']:6.3f} {p['theta']:6.3f} {p['v']:6.3f} {p['omega']:6.3f}")
print("violations:", ", ".join(f"{k} {v:.3g}" for k, v in r["violations"].items()))
print("full result: build/demo_result.json")
PY
