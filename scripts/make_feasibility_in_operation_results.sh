#!/usr/bin/env bash
# Regenerates results/feasibility_in_operation/ (per-throw CSV and summary per
# configuration, tables, PNG plot, SQLite database) from a built catchopt:
#   scripts/make_feasibility_in_operation_results.sh [BUILD_DIR] [THROWS]
# Seeded random throws, fixed catch point, every failed re-solve put down to
# a cause by the exact oracle (solvers/failure_cause.hpp).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
throws="${2:-40}"
seed=21
bin="$build/cli/catchopt"
out="$root/results/feasibility_in_operation"
cfg="$root/experiments/feasibility_in_operation.yaml"
[ -x "$bin" ] || { echo "no catchopt binary at $bin" >&2; exit 2; }
mkdir -p "$out/runs"

run() {  # name, objective, discretization, least_time_fallback
  local name="$1"
  "$bin" catch-study --config "$cfg" --throws "$throws" --seed "$seed" --json --out "$out/runs/$name" \
    --objective "$2" --set "discretization=$3" --set "loop.least_time_fallback=$4" > /dev/null
  echo "$name done"
}
for objective in time energy time-energy; do
  for scheme in midpoint safe; do run "${objective}_${scheme}" "$objective" "$scheme" true; done
done
# The report's loop keeps the last good solution: the loss without the fallback.
for scheme in midpoint safe; do run "time_${scheme}_no_fallback" time "$scheme" false; done

python3 "$root/scripts/feasibility_in_operation_tables.py" "$out" "$throws" "$seed"
(cd "$out" && gnuplot "$root/results/feasibility_in_operation/plot.gp")
echo "results in $out"
