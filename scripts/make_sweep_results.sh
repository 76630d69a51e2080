#!/usr/bin/env bash
# Runs the shipped sweeps (experiments/*.yaml with a sweep: section) into
# results/NAME/ and draws their plots. Resumes what is already stored, so a
# rerun after an interruption finishes the job. Arguments: sweep names
# (default: all), e.g. scripts/make_sweep_results.sh grid_size b_init
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
catchopt="${CATCHOPT:-$root/build/cli/catchopt}"
jobs="${JOBS:-$(nproc)}"
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(grid_size grid_size_ball b_init random_catch_points solver_comparison)
cd "$root"
for name in "${names[@]}"; do
  echo "== $name"
  "$catchopt" sweep "experiments/$name.yaml" --out "results/$name" --jobs "$jobs" --resume \
    --cell-timeout 300 --progress lines
  if [ -f "results/$name/plots.gp" ]; then
    gnuplot -e "dir='results/$name'" "results/$name/plots.gp"
  fi
done
