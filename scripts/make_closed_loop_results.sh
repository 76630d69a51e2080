#!/usr/bin/env bash
# Regenerates results/closed_loop/ (CSV, summaries, PNG plots) from a built
# catchopt binary:  scripts/make_closed_loop_results.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
bin="$build/cli/catchopt"
out="$root/results/closed_loop"
cfg="$root/experiments/closed_loop.yaml"
moving="$root/experiments/closed_loop_moving.yaml"
[ -x "$bin" ] || { echo "no catchopt binary at $bin" >&2; exit 2; }
mkdir -p "$out"

run() {  # name, args...
  local name="$1"; shift
  "$bin" simulate --out "$out/$name" --json "$@" > "$out/$name.json"
  echo "$name: $(cat "$out/$name.json")"
}

# Tracking error: N = 15 / 30 at 4 ms, N = 15 at 1 ms.
run n15_ts4 --config "$cfg" --N 15 --ts 0.004
run n30_ts4 --config "$cfg" --N 30 --ts 0.004
run n15_ts1 --config "$cfg" --N 15 --ts 0.001
run n30_ts1 --config "$cfg" --N 30 --ts 0.001
# The same throw on the report's problem (torque limits at midpoints only, no
# speed limits, no viscous friction in the optimizer, no rotor inertia).
run report_problem --config "$cfg" --N 15 --ts 0.004 --set velocity_limits=false --set discretization=midpoint \
  --set friction=coulomb --set armature=none
# The report's per-interval loop (re-solve after floor(dt_0 / Ts) samples).
sed 's/resolve: every_sample/resolve: per_interval/' "$cfg" > "$out/per_interval.yaml"
run n15_ts4_per_interval --config "$out/per_interval.yaml" --N 15 --ts 0.004
# First-step error against b_init: 2.5 vs 3 and a sweep.
for b in 0 0.5 1 1.5 2 2.5 3 4 6 10; do
  run "binit_$b" --config "$cfg" --N 15 --ts 0.004 --b-init "$b"
done
# Moving catch point.
run moving --config "$moving"
# Time-optimal (reachability) beside energy-optimal (the config's ipm).
run time_optimal --config "$cfg" --objective time --solver reachability
run energy_optimal --config "$cfg" --objective energy
# Backends in the loop (the report's termination tolerance, 1, in a second set).
for s in conic reduced ipm ipopt nlopt ceres; do run "backend_$s" --config "$cfg" --solver "$s"; done
# The conic backend in the 1 kHz loop (N = 15 and 30), beside the shipped reduced one (n15_ts1, n30_ts1).
run conic_n15_ts1 --config "$cfg" --N 15 --ts 0.001 --solver conic
run conic_n30_ts1 --config "$cfg" --N 30 --ts 0.001 --solver conic
sed 's/termination_tolerance: 0.25/termination_tolerance: 1.0/' "$cfg" > "$out/report_termination.yaml"
run report_termination --config "$out/report_termination.yaml" --N 15 --ts 0.004

# First-step velocity error of joint 5 per b_init: |qd_err5| of the first
# sample the first computed command acts on. closed_loop.yaml takes the
# default one-sample actuation delay, so that is the second sample (the drives
# hold q_init in the first, whatever b_init is).
delay=1
{
  echo "b_init first_step_qd_err5 max_abs_qd_err5"
  for b in 0 0.5 1 1.5 2 2.5 3 4 6 10; do
    awk -F, -v b="$b" -v row=$((2 + delay)) 'NR==1{for(i=1;i<=NF;i++) if($i=="qd_err5") c=i; next}
      NR==row{first=$c} {v=$c<0?-$c:$c; if(v>m) m=v} END{printf "%s %g %g\n", b, (first<0?-first:first), m}' \
      "$out/binit_$b/closed_loop.csv"
  done
} > "$out/binit_sweep.dat"

# One table of every run's summary (summary.md).
python3 - "$out" > "$out/summary.md" <<'PY'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
print("| run | caught | pos. error [mm] | tool speed at T_catch [m/s] | duration [s] | energy [s] | failed/solves | regenerations | median / p99 / max solve, CPU [ms] | solves over Ts (wall) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for f in sorted(out.glob("*.json")):
    d = json.loads(f.read_text())
    print(f"| {f.stem} | {d['caught']} | {1e3*d['catch_position_error_m']:.1f} | {d['catch_velocity_error']:.3f} | "
          f"{d['duration_s']:.3f} | {d['energy']:.4f} | {d['failed_solves']}/{d['solves']} | {d['regenerations']} | "
          f"{d['median_solve_cpu_ms']:.2f} / {d['p99_solve_cpu_ms']:.2f} / {d['max_solve_cpu_ms']:.2f} | {d['solves_over_sample_time']} |")
PY

cd "$out"
for gp in "$root"/results/closed_loop/*.gp; do gnuplot "$gp"; done
echo "results in $out"
