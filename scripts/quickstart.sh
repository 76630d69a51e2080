#!/usr/bin/env bash
# Installs what is missing, builds, and re-creates the report's findings on
# our model in a few minutes: `catchopt reproduce --quick` writes
# results/report-quick/REPORT.md (the report's claim, ours, agree / differ,
# links to every table, plot and experiment file). The full run, committed
# in results/report/, is `catchopt reproduce --out results/report`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
out="${OUT:-$root/results/report-quick}"

"$root/scripts/install_deps.sh"
BUILD_DIR="$build_dir" "$root/scripts/build.sh"
catchopt="$build_dir/cli/catchopt"

"$catchopt" model info
echo
"$catchopt" reproduce --quick --out "$out"
echo
echo "catchopt: the report re-created in $out/REPORT.md"
