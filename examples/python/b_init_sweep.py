"""A b_init sweep through the Python API: the energy-optimal duration and
energy of the reference scenario over initial path speeds, solved on a
thread pool (the binding releases the GIL during each solve), with the
reachability oracle's exact interval of feasible b_init shaded.

    PYTHONPATH=build/python python3 examples/python/b_init_sweep.py OUT_DIR
"""

from concurrent.futures import ThreadPoolExecutor

import matplotlib.pyplot as plt
import numpy as np

import catchopt
from _common import REFERENCE, output_path

scenario = catchopt.Scenario.load(REFERENCE, N=40)
b_inits = np.linspace(0.0, 12.0, 25)
with ThreadPoolExecutor(max_workers=2) as pool:
    results = list(pool.map(lambda b: catchopt.solve(scenario, solver="ipm", b_init=float(b)), b_inits))
verdict = catchopt.feasibility(scenario)
lower, upper = verdict.b_init_interval

optimal = np.array([r.status == "optimal" for r in results])
T = np.array([r.T for r in results])
E = np.array([r.E for r in results])
print(f"feasible b_init: [{lower:.3f}, {upper:.3f}] 1/s^2; {optimal.sum()} of {len(results)} cells optimal")

figure, axes = plt.subplots(figsize=(7, 4))
axes.plot(b_inits[optimal], T[optimal], "o-", label="T [s]")
axes.plot(b_inits[optimal], E[optimal], "s-", label="E [s]")
axes.axvspan(lower, min(upper, b_inits[-1]), color="tab:green", alpha=0.1, label="oracle: feasible b_init")
axes.set(xlabel="b_init [1/s^2]", title="energy-optimal reference scenario, N = 40 (ipm)")
axes.grid(True)
axes.legend()
figure.tight_layout()
figure.savefig(output_path("b_init_sweep.png"), dpi=120)
