#!/usr/bin/env bash
# install_test.sh BUILD SOURCE PYTHON_DIR: installs BUILD into a temporary
# prefix, builds python/tests/consumer against it with find_package(catchopt),
# and checks that the consumer, the installed catchopt program and the
# installed Python module (imported by a python3 with a clean environment)
# give the same T and E for the reference scenario with every backend.
set -euo pipefail
build="$1" source="$2" python_dir="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
# Out of the build tree: python3 puts the working directory first on sys.path.
cd "$work"

cmake --install "$build" --prefix "$prefix" > "$work/install.log"
# Nothing of the build or source tree may be needed at run time: the
# reference scenario is copied out, and the source tree's robots are not
# reachable from the prefix.
cp "$source/experiments/reference.yaml" "$work/reference.yaml"
# At N = 15: NLopt's dense SLSQP takes minutes per solve at the file's N = 50
# on the default problem (docs/backends.md), and every backend runs here.
sed -i 's/^  N: 50 /  N: 15 /' "$work/reference.yaml"
grep -q '^  N: 15 ' "$work/reference.yaml"
test -f "$prefix/share/catchopt/robots/irb120/irb120.urdf"
test -f "$prefix/lib/cmake/catchopt/catchoptConfig.cmake"

cmake -S "$source/python/tests/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/consumer-configure.log"
cmake --build "$work/consumer" -j2 > "$work/consumer-build.log"

clean_env=(env -i PATH=/usr/bin:/bin HOME="$work" LANG=C.UTF-8)
backends=$("${clean_env[@]}" "$prefix/bin/catchopt" solvers --json |
  python3 -c 'import json,sys; d=json.load(sys.stdin); print(" ".join(b["name"] for b in d["solvers"]))')
echo "backends: $backends"

# Energy-optimal (the reference) and time-optimal (which reachability solves too).
for objective in energy time; do
  # The consumer lives outside the prefix: it is told where the robots are.
  "${clean_env[@]}" CATCHOPT_ROBOTS="$prefix/share/catchopt/robots" "$work/consumer/consumer" "$work/reference.yaml" \
    "$objective" $backends > "$work/consumer_$objective.txt"
  for backend in $backends; do
    "${clean_env[@]}" "$prefix/bin/catchopt" solve --config "$work/reference.yaml" --solver "$backend" \
      --objective "$objective" --json > "$work/cli_${backend}_$objective.json"
  done
done

"${clean_env[@]}" PYTHONPATH="$prefix/$python_dir" python3 - "$work" "$prefix" <<'PY'
import json, math, os, sys
work, prefix = sys.argv[1], sys.argv[2]
import catchopt
assert catchopt.__file__.startswith(prefix), catchopt.__file__
assert catchopt.robots_folder().startswith(prefix), catchopt.robots_folder()
scenario = catchopt.Scenario.load(os.path.join(work, "reference.yaml"))
def same(value, expected):
    # The CLI writes NaN (no solution: reachability solves time-optimal problems only) as null.
    expected = math.nan if expected is None else expected
    if math.isnan(expected):
        return math.isnan(value)
    return abs(value - expected) <= 1e-12 * max(1.0, abs(expected))
for objective in ("energy", "time"):
    consumer = {line.split()[0]: (float(line.split()[1]), float(line.split()[2]))
                for line in open(os.path.join(work, f"consumer_{objective}.txt"))}
    for backend in catchopt.solvers():
        cli = json.load(open(os.path.join(work, f"cli_{backend}_{objective}.json")))
        result = catchopt.solve(scenario, solver=backend, objective=objective)
        assert result.status == cli["status"], (backend, result.status, cli["status"])
        for name, value, expected in (("T", result.T, cli["duration_s"]), ("E", result.E, cli["energy"]),
                                      ("consumer T", consumer[backend][0], cli["duration_s"]),
                                      ("consumer E", consumer[backend][1], cli["energy"])):
            assert same(value, expected), (backend, objective, name, value, expected)
        print(f"{objective:6s} {backend:12s}: {result.status} T = {result.T:.9f} s, E = {result.E:.9f} s "
              "(CLI, consumer and Python agree)")
PY
echo "install test passed"
