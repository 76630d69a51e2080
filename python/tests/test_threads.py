"""The GIL is released during solves, and a thread pool gives the results of
sequential solves for every backend (Ipopt serialized in the binding)."""

import threading
import time
from concurrent.futures import ThreadPoolExecutor

from conftest import REFERENCE


def test_python_thread_runs_during_a_solve(catchopt):
    stamps = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=ticker)
    thread.start()
    try:
        # A solve long enough to span many of the ticker's sleeps.
        start = time.perf_counter()
        catchopt.solve(REFERENCE, solver="ipopt", N=300, objective="time-energy")
        end = time.perf_counter()
    finally:
        stop.set()
        thread.join()
    # With the GIL held through the solve no stamp could fall inside it.
    inside = [t for t in stamps if start < t < end]
    assert len(inside) >= 3, (len(inside), end - start)


def test_thread_pool_equals_sequential_for_every_backend(catchopt):
    b_inits = [0.5, 1.5, 2.5, 4.0]
    for backend in catchopt.solvers():
        # N = 15: NLopt's dense SLSQP is slow on the default problem at larger N.
        jobs = [dict(solver=backend, N=15, b_init=b) for b in b_inits]
        sequential = [catchopt.solve(REFERENCE, **job) for job in jobs]
        with ThreadPoolExecutor(max_workers=2) as pool:
            parallel = list(pool.map(lambda job: catchopt.solve(REFERENCE, **job), jobs))
        for one, other in zip(sequential, parallel):
            assert (one.status, one.iterations) == (other.status, other.iterations), backend
            assert one.T == other.T or (one.T != one.T and other.T != other.T), backend
            assert one.E == other.E or (one.E != one.E and other.E != other.E), backend
            assert list(one.b) == list(other.b), backend
