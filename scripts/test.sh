#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite.
#   scripts/test.sh            # Release build in build/
#   BUILD_DIR=... scripts/test.sh -DCATCHOPT_SANITIZE=ON   # any other build
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"

"$root/scripts/install_deps.sh"
BUILD_DIR="$build_dir" "$root/scripts/build.sh" "$@"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)"
