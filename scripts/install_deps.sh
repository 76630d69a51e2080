#!/usr/bin/env bash
# Installs the Debian 12 packages catchopt builds against, only those that
# are missing (apt-get update runs only when something is missing).
set -euo pipefail

packages=(
  g++ cmake make pkg-config
  libeigen3-dev coinor-libipopt-dev libceres-dev libsuitesparse-dev
  libnlopt-cxx-dev liburdfdom-dev libtinyxml-dev libyaml-cpp-dev libcli11-dev
  nlohmann-json3-dev libsqlite3-dev libgtest-dev libbenchmark-dev
  gnuplot-nox python3
  slurm-wlm munge libssl-dev zlib1g-dev
  pybind11-dev python3-dev python3-numpy python3-pandas python3-matplotlib python3-pytest
  clang  # the libFuzzer targets (fuzz/, scripts/fuzz.sh)
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "catchopt: all ${#packages[@]} Debian packages present"
  exit 0
fi

echo "catchopt: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "catchopt: error: installing packages needs root (run as root, or install: ${missing[*]})" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
