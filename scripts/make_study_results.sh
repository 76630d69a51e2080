#!/usr/bin/env bash
# Regenerates the folders of the studies beyond the report, results/NAME/
# (README.md, tables, PNG plots, results.sqlite and results.csv), from a
# built catchopt: each is the folder `catchopt reproduce --only NAME` writes,
# run on the defaults and copied here.
#   scripts/make_study_results.sh [NAME ...]   (default: pareto calibration)
#   CATCHOPT=path/to/catchopt scripts/make_study_results.sh pareto
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
catchopt="${CATCHOPT:-$root/build/cli/catchopt}"
[ -x "$catchopt" ] || { echo "no catchopt binary at $catchopt" >&2; exit 2; }
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(pareto calibration)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for name in "${names[@]}"; do
  case "$name" in
    pareto|calibration) ;;
    *) echo "unknown study '$name' (pareto, calibration)" >&2; exit 2 ;;
  esac
  echo "== $name"
  "$catchopt" reproduce --only "$name" --out "$tmp/$name" --progress lines
  rm -rf "$root/results/$name"
  cp -r "$tmp/$name/$name" "$root/results/$name"
  echo "wrote results/$name"
done
