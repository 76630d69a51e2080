"""The Python call overhead of catchopt.solve, and a 2-thread pool against
sequential solves (docs/python.md#performance).

For each backend, the reference scenario at N = 50 (energy-optimal; time-
optimal for reachability, which solves only that; solver and objective
preset in the Scenario, so that solve() parses nothing) is solved REPEATS times through
catchopt.solve() and REPEATS times by the same C++ function called from C++
in the same process (catchopt._catchopt._time_cpp_solves); the two kinds
alternate in rounds so that the machine's load hits both alike. Medians of
each and their ratio are printed. Then 2 x JOBS solves run sequentially and
on a ThreadPoolExecutor(2).

    PYTHONPATH=build/python python3 benchmarks/python/bench_python.py [REPEATS] [JOBS]
"""

import os
import statistics
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import catchopt

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
REFERENCE = os.path.join(SOURCE_DIR, "experiments", "reference.yaml")


def python_times(scenario, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        catchopt.solve(scenario)
        times.append((time.perf_counter() - start) * 1e3)
    return times


OBJECTIVE = {"reachability": "time"}


def scenario_for(backend, **overrides):
    return catchopt.Scenario.load(REFERENCE, solver=backend, N=50, objective=OBJECTIVE.get(backend, "energy"),
                                  **overrides)


def overhead(backend, repeats, rounds=20):
    scenario = scenario_for(backend)
    catchopt.solve(scenario)  # warm: the robot model is loaded once per process
    python, cpp = [], []
    per_round = max(1, repeats // rounds)
    for _ in range(rounds):
        python += python_times(scenario, per_round)
        cpp += catchopt._catchopt._time_cpp_solves(scenario, per_round)
    p, c = statistics.median(python), statistics.median(cpp)
    print(f"{backend:13s} N=50: C++ median {c:8.3f} ms, Python median {p:8.3f} ms, "
          f"overhead {p - c:+7.3f} ms ({100 * (p / c - 1):+.2f} %), n = {len(python)} each")


def pool_speedup(backend, jobs):
    scenarios = [scenario_for(backend, b_init=0.5 + 0.1 * k) for k in range(jobs)]
    start = time.perf_counter()
    sequential = [catchopt.solve(s) for s in scenarios]
    sequential_s = time.perf_counter() - start
    with ThreadPoolExecutor(max_workers=2) as pool:
        start = time.perf_counter()
        parallel = list(pool.map(catchopt.solve, scenarios))
        parallel_s = time.perf_counter() - start
    assert [(r.status, r.T) for r in sequential] == [(r.status, r.T) for r in parallel]
    assert all(r.status == "optimal" for r in sequential), [r.status for r in sequential]
    print(f"{backend:13s} {jobs} solves: sequential {sequential_s * 1e3:8.1f} ms, 2 threads {parallel_s * 1e3:8.1f} ms, "
          f"speed-up {sequential_s / parallel_s:.2f}x")


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    jobs = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    print(f"catchopt Python overhead, {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    for backend in ("reachability", "ipm"):
        overhead(backend, repeats)
    for backend in ("reachability", "ipm", "ipopt"):
        pool_speedup(backend, jobs)


if __name__ == "__main__":
    main()
