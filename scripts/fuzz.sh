#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (ASan + UBSan + coverage)
# in their own build folder and runs each for a bounded time on its seed
# corpus (the shipped files and tests/bad_inputs/). A crash, a leak, an
# exception other than InputError or undefined behaviour fails the script;
# the crashing input is left in $BUILD_DIR/findings/ (commit it to
# fuzz/regressions/<target>/ as a regression test: it is replayed first).
#   scripts/fuzz.sh              # 60 s per target
#   FUZZ_SECONDS=600 scripts/fuzz.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build-fuzz}"
seconds="${FUZZ_SECONDS:-60}"
targets=(fuzz_urdf fuzz_scenario_yaml fuzz_sweep_yaml fuzz_vector_argument)

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DCATCHOPT_FUZZ=ON -DCATCHOPT_BUILD_TESTS=OFF \
  -DCATCHOPT_BUILD_BENCHMARKS=OFF -DCATCHOPT_WERROR=ON "$@" >/dev/null
cmake --build "$build_dir" -j "$(nproc)" --target "${targets[@]}"

# Seed corpora: every shipped file of the reader's kind and the bad inputs.
seeds() {
  case "$1" in
    fuzz_urdf) find "$root/robots" "$root/tests/bad_inputs/files/urdf" -name '*.urdf' ;;
    fuzz_scenario_yaml) find "$root/experiments" "$root/tests/bad_inputs/files/yaml" "$root/tests/bad_inputs/files/sim" \
                          -maxdepth 2 -name '*.yaml' ;;
    fuzz_sweep_yaml) find "$root/experiments" "$root/tests/bad_inputs/files/sweep" -maxdepth 2 -name '*.yaml' ;;
    fuzz_vector_argument) grep -ho -- '--\(q\|qd\|qdd\|ball-pos\|ball-vel\) [^ ]*' "$root/tests/bad_inputs/cases.txt" \
                            "$root/docs/cli.md" | cut -d' ' -f2 | sort -u | head -100 ;;
  esac
}

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/.ci/lsan.supp"
mkdir -p "$build_dir/findings"
for target in "${targets[@]}"; do
  corpus="$build_dir/corpus/$target"
  mkdir -p "$corpus"
  if [ "$target" = fuzz_vector_argument ]; then
    n=0; while IFS= read -r line; do printf '%s' "$line" > "$corpus/seed_$n"; n=$((n + 1)); done < <(seeds "$target")
  else
    while IFS= read -r file; do cp "$file" "$corpus/"; done < <(seeds "$target")
  fi
  regressions="$root/fuzz/regressions/$target"
  if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
    echo "== $target: replaying $(ls "$regressions" | wc -l) committed findings"
    "$build_dir/fuzz/$target" -rss_limit_mb=2048 "$regressions"/*
  fi
  echo "== $target: fuzzing for $seconds s"
  # -max_len 64 KB covers the shipped files; -timeout: an input taking more than 10 s is a hang.
  log="$build_dir/findings/$target.log"
  if ! "$build_dir/fuzz/$target" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$build_dir/findings/$target-" "$corpus" >"$log" 2>&1; then
    # The sanitizer's or libFuzzer's report up to its SUMMARY line (the stack
    # trace; the shadow-byte map stays in the log), then the crashing input.
    sed -n '/==[0-9]*== *ERROR\|runtime error:\|deadly signal/,/^SUMMARY/p' "$log" | head -80
    grep -E '^(MS: |artifact_prefix|Base64: )' "$log" || tail -40 "$log"
    echo "fuzz: $target found a failing input; see $build_dir/findings/" >&2
    exit 1
  fi
  # The last status line (coverage cov:, features ft:, corpus size, exec/s) and the totals.
  grep -E '^#[0-9]+' "$log" | tail -1
  grep -E 'stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$log" || true
done
echo "fuzz: all ${#targets[@]} targets ran $seconds s each without a finding"
