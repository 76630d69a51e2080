#!/usr/bin/env bash
# results/catch_success: time-optimal, energy-optimal and time-energy motion
# (three weights) compared on the same seeded catchable throws through the
# whole online chain (experiments/catch_success.yaml, docs/experiments.md,
# "Studies"). Runs the finding catch_success of `catchopt reproduce` (the same
# cells, keys and tables as `catchopt catch-study --study
# experiments/catch_success.yaml --out DIR`) and copies its folder: README.md,
# variants.md / .csv, records.csv, summary.json, results.sqlite, the PNG
# plots with their gnuplot scripts and data, and the two experiment files.
#   scripts/make_catch_success_results.sh
# Environment: CATCHOPT (the program, default build/cli/catchopt), JOBS
# (worker processes, default nproc), QUICK=1 (the quick study, into
# results-quick/catch_success).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
catchopt="${CATCHOPT:-$root/build/cli/catchopt}"
jobs="${JOBS:-$(nproc)}"
[ -x "$catchopt" ] || { echo "no catchopt program at $catchopt" >&2; exit 2; }
quick=()
target="$root/results/catch_success"
if [ "${QUICK:-0}" = 1 ]; then
  quick=(--quick)
  target="$root/results-quick/catch_success"
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cd "$root"
"$catchopt" reproduce "${quick[@]}" --only catch_success --out "$out" --jobs "$jobs" --progress lines
rm -rf "${target:?}"
mkdir -p "$target"
cp -r "$out/catch_success/." "$target/"
echo "$target: $(ls "$target" | tr '\n' ' ')"
