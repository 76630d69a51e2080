#!/usr/bin/env bash
# Regenerates results/feasibility_in_operation/ (per-throw CSV and summary per
# configuration, tables, PNG plot, SQLite database) from a built catchopt:
#   scripts/make_feasibility_in_operation_results.sh [BUILD_DIR] [THROWS]
# Seeded random throws, fixed catch point, every failed re-solve put down to
# a cause by the exact oracle (solvers/failure_cause.hpp).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
throws="${2:-50}"
seed=21
bin="$build/cli/catchopt"
out="$root/results/feasibility_in_operation"
cfg="$root/experiments/feasibility_in_operation.yaml"
[ -x "$bin" ] || { echo "no catchopt binary at $bin" >&2; exit 2; }
mkdir -p "$out/runs"

run() {  # name, objective, discretization, least_time_fallback, extra arguments...
  local name="$1" objective="$2" scheme="$3" fallback="$4"; shift 4
  "$bin" catch-study --config "$cfg" --throws "$throws" --seed "$seed" --json --out "$out/runs/$name" \
    --objective "$objective" --set "discretization=$scheme" --set "loop.least_time_fallback=$fallback" "$@" > /dev/null
  echo "$name done"
}
# The loop as shipped (speed limits, viscous friction in the optimizer,
# least-time fallback on), and without the fallback (the report's loop keeps
# the last good solution): the causes must not depend on it.
for objective in time energy time-energy; do
  for scheme in midpoint safe; do
    run "${objective}_${scheme}" "$objective" "$scheme" true
    run "${objective}_${scheme}_no_fallback" "$objective" "$scheme" false
  done
done
# The report's problem (torque limits only, Coulomb friction in the
# optimizer), time-optimal: with the mismatched plant, and with a plant that
# is the optimizer's model (no scale, no seeded mismatch, no viscous friction).
report=(--set velocity_limits=false --set friction=coulomb)
matched=(--mismatch 0 --set loop.plant.mass_scale=1 --set loop.plant.inertia_scale=1
         --set loop.plant.viscous_friction_scale=0)
for scheme in midpoint safe; do
  run "time_${scheme}_report_problem" time "$scheme" true "${report[@]}"
  run "time_${scheme}_report_problem_matched" time "$scheme" true "${report[@]}" "${matched[@]}"
done

python3 "$root/scripts/feasibility_in_operation_tables.py" "$out" "$throws" "$seed"
(cd "$out" && gnuplot "$root/results/feasibility_in_operation/plot.gp")
echo "results in $out"
