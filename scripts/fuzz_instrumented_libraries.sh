#!/usr/bin/env bash
# scripts/fuzz.sh with the parsers' own libraries instrumented as well.
# Debian's TinyXML, urdfdom and yaml-cpp are built without ASan, so a fuzz
# target sees their memory errors only when one reaches a libc call ASan
# intercepts (docs/fuzzing.md). This script builds the three from their
# Debian source packages with clang, ASan, UBSan and coverage as shared
# libraries of the system's sonames, and runs scripts/fuzz.sh with them
# first on LD_LIBRARY_PATH: the targets load them unchanged.
#   scripts/fuzz_instrumented_libraries.sh               # 60 s per target
#   FUZZ_SECONDS=600 scripts/fuzz_instrumented_libraries.sh
# Needs `apt-get source` (a deb-src line for bookworm) unless SOURCES names
# a folder holding the unpacked tinyxml-*, urdfdom-* and yaml-cpp-* trees.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build-fuzz}"
sources="${SOURCES:-$build_dir/library-sources}"
libs="$build_dir/instrumented-libraries"
flags="-O1 -g1 -fPIC -fsanitize=address,undefined -fsanitize=fuzzer-no-link"
system=/usr/lib/x86_64-linux-gnu
mkdir -p "$sources" "$libs"

tree() { find "$sources" -maxdepth 1 -type d -name "$1-[0-9]*" | sort | tail -1; }
for package in tinyxml urdfdom yaml-cpp; do
  if [ -z "$(tree "$package")" ]; then
    (cd "$sources" && apt-get source -qq "$package") || {
      echo "fuzz_instrumented_libraries: 'apt-get source $package' failed: add a deb-src line or set SOURCES" >&2
      exit 2
    }
  fi
done
soname() { objdump -p "$1" | awk '/SONAME/ {print $2}'; }

# TinyXML: Debian builds it with TIXML_USE_STL (its tinyxml.h defines it too).
tinyxml="$(tree tinyxml)"
tinyxml_soname="$(soname "$system/libtinyxml.so")"
clang++ $flags -DTIXML_USE_STL -shared -Wl,-soname,"$tinyxml_soname" \
  "$tinyxml"/{tinyxml,tinyxmlparser,tinyxmlerror,tinystr}.cpp -o "$libs/$tinyxml_soname"

# urdfdom's model parser and yaml-cpp: their own CMake builds, shared.
cmake_library() {  # source tree, build folder, target, extra CMake arguments...
  local tree="$1" out="$2" target="$3"
  shift 3
  cmake -S "$tree" -B "$out" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELEASE= -DCMAKE_C_FLAGS_RELEASE= \
    "$@" >/dev/null
  cmake --build "$out" -j "$(nproc)" --target "$target" >/dev/null
}
cmake_library "$(tree urdfdom)" "$build_dir/urdfdom-instrumented" urdfdom_model -DBUILD_TESTING=OFF
cp -a "$build_dir"/urdfdom-instrumented/lib/liburdfdom_model.so."$(soname "$system/liburdfdom_model.so" |
  sed 's/liburdfdom_model.so.//')"* "$libs/"
cmake_library "$(tree yaml-cpp)" "$build_dir/yaml-cpp-instrumented" yaml-cpp -DYAML_BUILD_SHARED_LIBS=ON \
  -DYAML_CPP_BUILD_TESTS=OFF -DYAML_CPP_BUILD_TOOLS=OFF
cp -a "$build_dir"/yaml-cpp-instrumented/libyaml-cpp.so.* "$libs/"

export LD_LIBRARY_PATH="$libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
# scripts/fuzz.sh builds the targets; check afterwards that they load ours.
"$root/scripts/fuzz.sh" "$@"
for target in fuzz_urdf fuzz_scenario_yaml; do
  if ldd "$build_dir/fuzz/$target" | grep -E 'libtinyxml\.so|libyaml-cpp\.so|liburdfdom_model\.so' | grep -vq "$libs"; then
    echo "fuzz_instrumented_libraries: $target did not load every instrumented library" >&2
    exit 1
  fi
done
