#!/usr/bin/env bash
# Installs what is missing, builds, and runs catchopt's main job on its
# default configuration: time- against energy-optimal motion on the
# reference scenario for both torque-limit sets (experiments/quickstart.yaml),
# every result verified, stored in results/quickstart/ and summarized.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
out="${OUT:-$root/results/quickstart}"

"$root/scripts/install_deps.sh"
BUILD_DIR="$build_dir" "$root/scripts/build.sh"
catchopt="$build_dir/cli/catchopt"

"$catchopt" model info
echo
# --resume: a second run reuses the stored, verified results.
"$catchopt" sweep "$root/experiments/quickstart.yaml" --out "$out" --resume --progress lines
echo
cat "$out/cells.md"
echo
echo "catchopt: results in $out (results.sqlite, results.csv, cells.md, summary.md)"
