"""A committed sweep database into pandas (catchopt.load_results): the
solver comparison of results/solver_comparison (docs/database.md), median
solve time per backend over the grid size, and how often each was optimal.

    PYTHONPATH=build/python python3 examples/python/solver_comparison.py OUT_DIR
"""

import os

import matplotlib.pyplot as plt

import catchopt
from _common import SOURCE_DIR, output_path

cells = catchopt.load_results(os.path.join(SOURCE_DIR, "results", "solver_comparison"))
optimal = cells[cells["status"] == "optimal"]
print(cells.groupby("solver")["status"].apply(lambda s: (s == "optimal").mean()).rename("optimal share").to_string())

medians = optimal.groupby(["N", "solver"])["solve_ms"].median().unstack("solver")
figure, axes = plt.subplots(figsize=(7, 4))
medians.plot(ax=axes, marker="o", logy=True)
axes.set(xlabel="N (grid points)", ylabel="median solve time [ms]",
         title="results/solver_comparison (as committed; timings of that run's machine)")
axes.grid(True, which="both")
figure.tight_layout()
figure.savefig(output_path("solver_comparison.png"), dpi=120)
