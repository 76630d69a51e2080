#!/usr/bin/env bash
# Installs what is missing, builds, and runs catchopt's main job on its
# default configuration.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"

"$root/scripts/install_deps.sh"
BUILD_DIR="$build_dir" "$root/scripts/build.sh"
"$build_dir/cli/catchopt" model info
