"""Time- and energy-optimal motion of the reference scenario (the IRB 120's
rest-to-catch cubic path, experiments/reference.yaml): both path-speed
profiles b(s) = s'^2 and the joint torques along the path, one figure.

    PYTHONPATH=build/python python3 examples/python/time_and_energy_optimal.py OUT_DIR
"""

import matplotlib.pyplot as plt
import numpy as np

import catchopt
from _common import REFERENCE, output_path

scenario = catchopt.Scenario.load(REFERENCE)
robot = catchopt.Robot(scenario.robot)
results = {objective: catchopt.solve(scenario, objective=objective, solver="ipm") for objective in ("time", "energy")}

figure, (speed, torque) = plt.subplots(1, 2, figsize=(11, 4))
for objective, result in results.items():
    print(f"{objective:6s}: {result.status}, T = {result.T:.4f} s, E = {result.E:.4f} s, "
          f"{result.iterations} iterations, {result.solve_ms:.1f} ms")
    speed.plot(result.s, result.b, label=f"{objective}-optimal (T = {result.T:.3f} s)")
    relative = np.abs(result.tau) / robot.torque_limits  # N x dof, per joint's peak limit
    torque.plot(result.s, relative.max(axis=1), label=f"{objective}-optimal")
speed.set(xlabel="s", ylabel="b = s'^2 [1/s^2]", title="path speed")
torque.set(xlabel="s", ylabel="max_j |tau_j| / tau_max_j", title="largest relative torque", ylim=(0, 1.05))
for axes in (speed, torque):
    axes.grid(True)
    axes.legend()
figure.tight_layout()
figure.savefig(output_path("time_and_energy_optimal.png"), dpi=120)
