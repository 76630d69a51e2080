#!/usr/bin/env bash
# Scaling figures of the sweep runner (docs/experiments.md, "Scaling"):
#  1. cells per second with --jobs 1 and --jobs 2 on a reduced grid-size
#     sweep (experiments/grid_size.yaml's base, peak limits, the backends
#     ipopt, reachability and ipm, N = 10, 20, 50, 100, 200: 25 cells; NLopt's
#     SLSQP and Ceres are left out, their cells run minutes each at N >= 50
#     and would measure one cell's length, not the runner), REPEATS runs
#     each, alternating;
#  2. the cost per cell beyond the solve: the worker process (pipe round
#     trip, scheduling) and the database write, on 40 near-free cells
#     (reachability, N = 5 ... 44, no oracle) with --jobs 1;
#  3. the projected wall time of every committed sweep (results/*/results.sqlite)
#     as a 64-task array: per task the sum of its round-robin shard's stored
#     worker_ms plus the measured per-cell overhead and one program start.
#   scripts/measure_sweep_scaling.sh [BUILD_DIR] [REPEATS]
# Prints medians; the machine it runs on is whatever it is (say how loaded).
set -euo pipefail
build=${1:-build}
repeats=${2:-2}
catchopt=$(realpath "$build/cli/catchopt")
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d /tmp/catchopt-scaling.XXXXXX)
trap 'rm -rf "$work"' EXIT

cat > "$work/grid.yaml" <<YAML
sweep:
  scenario: $root/experiments/reference.yaml
  parameters:
    torque_limits: [peak]
    objective: [time, energy]
    solver: [ipopt, reachability, ipm]
    N: [10, 20, 50, 100, 200]
  exclude:
    - {solver: reachability, objective: energy}
YAML
cat > "$work/tiny.yaml" <<YAML
sweep:
  scenario: $root/experiments/reference.yaml
  parameters:
    objective: [time]
    solver: [reachability]
    N: {range: [5, 44, 1]}
YAML

echo "machine: $(nproc) cores, load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
run() {  # run SPEC JOBS NAME -> prints "cells wall_s worker_ms store_ms"
  "$catchopt" sweep "$1" --out "$work/$3" --jobs "$2" --progress none ${4:-} > "$work/$3.log" 2> "$work/$3.err" ||
    { cat "$work/$3.err" >&2; echo "measure_sweep_scaling: the sweep failed" >&2; exit 1; }
  python3 - "$work/$3.log" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
ran, wall = re.search(r"(\d+) run \(.*\) in ([0-9.e+-]+) s", text).groups()
worker, store = re.search(r"per cell: ([0-9.e+-]+) ms in the worker, ([0-9.e+-]+) ms database write", text).groups()
print(ran, wall, worker, store)
PY
}
median() { python3 -c "import statistics,sys; print(statistics.median(float(x) for x in sys.argv[1:]))" "$@"; }

declare -a wall1 wall2
for r in $(seq "$repeats"); do
  read -r cells w _ _ < <(run "$work/grid.yaml" 1 "j1_$r")
  wall1+=("$w")
  read -r cells w _ _ < <(run "$work/grid.yaml" 2 "j2_$r")
  wall2+=("$w")
done
m1=$(median "${wall1[@]}"); m2=$(median "${wall2[@]}")
python3 -c "
c, a, b = $cells, $m1, $m2
print(f'reduced grid ({c} cells, {$repeats} runs each, median): --jobs 1 {a:.1f} s = {c/a:.2f} cells/s; --jobs 2 {b:.1f} s = {c/b:.2f} cells/s; speed-up {a/b:.2f}x')"
echo "  walls --jobs 1: ${wall1[*]}; --jobs 2: ${wall2[*]}"

declare -a over store_ms
for r in $(seq "$repeats"); do
  read -r cells w worker store < <(run "$work/tiny.yaml" 1 "tiny_$r" --no-oracle)
  over+=("$(python3 -c "print(1e3 * $w / $cells - $worker)")")
  store_ms+=("$store")
  tiny_worker=$worker
done
overhead=$(median "${over[@]}"); store=$(median "${store_ms[@]}")
start=$( { /usr/bin/time -f %e "$catchopt" sweep --status "$work/tiny_1" > /dev/null; } 2>&1 | tail -1)
echo "per cell beyond the solve (40 cells of ${tiny_worker} ms, --jobs 1, median): ${overhead} ms wall, of which ${store} ms the database write; program start (sweep --status) ${start} s"

python3 - "$root" "$overhead" "$start" <<'PY'
import glob, os, sqlite3, sys
root, overhead_ms, start_s = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
K = 64
total_cpu = 0.0
rows = []
for path in sorted(glob.glob(os.path.join(root, "results", "*", "results.sqlite"))):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    cells = db.execute("SELECT cell_index, worker_ms FROM cells ORDER BY cell_index").fetchall()
    shards = [0.0] * K
    for index, ms in cells:
        shards[index % K] += (ms or 0.0) + overhead_ms
    cpu = sum(ms or 0.0 for _, ms in cells) / 1e3
    total_cpu += cpu
    wall = max(shards) / 1e3 + start_s
    rows.append((os.path.basename(os.path.dirname(path)), len(cells), cpu, wall))
    print(f"  {rows[-1][0]}: {len(cells)} cells, {cpu:.0f} s of worker time; 64-task array: {wall:.1f} s (longest task)")
print(f"all committed sweeps: {sum(r[1] for r in rows)} cells, {total_cpu:.0f} s of worker time in one process; "
      f"as 64-task arrays, one after another: {sum(r[3] for r in rows):.0f} s, plus queueing and one merge each")
PY
