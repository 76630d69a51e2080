#!/usr/bin/env bash
# The studies beyond the report into results/: the time-energy Pareto front
# (experiments/studies/pareto.yaml -> results/pareto), the calibrated reading
# of the report's numbers (experiments/studies/calibration.yaml ->
# results/calibration), path choice against thermal energy
# (experiments/path_energy.yaml -> results/path_energy) and the sensitivity
# of the energy-optimal catch (experiments/sensitivity.yaml and
# sensitivity_noise.yaml -> results/sensitivity). Runs their findings of
# `catchopt reproduce` and copies each finding's folder (README.md, tables,
# plots with their gnuplot scripts and data, databases) to results/ID.
# Arguments: finding ids (default: all four). QUICK=1 runs
# the quick variants (into results-quick/ID instead).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
catchopt="${CATCHOPT:-$root/build/cli/catchopt}"
jobs="${JOBS:-$(nproc)}"
ids=("$@")
[ ${#ids[@]} -gt 0 ] || ids=(pareto calibration path_energy sensitivity)
quick=()
target="$root/results"
if [ "${QUICK:-0}" = 1 ]; then
  quick=(--quick)
  target="$root/results-quick"
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
only=()
for id in "${ids[@]}"; do only+=(--only "$id"); done
cd "$root"
"$catchopt" reproduce "${quick[@]}" "${only[@]}" --out "$out" --jobs "$jobs" --progress lines
for id in "${ids[@]}"; do
  rm -rf "${target:?}/$id"
  mkdir -p "$target/$id"
  cp -r "$out/$id/." "$target/$id/"
  echo "$target/$id: $(ls "$target/$id" | tr '\n' ' ')"
done
