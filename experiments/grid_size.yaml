description: >
  Grid size: feasibility, objective, duration T, normalized energy E and
  solve time against the number of grid points N, per backend and
  objective, on the reference path (experiments/reference.yaml).
sweep:
  scenario: reference.yaml
  parameters:
    torque_limits: [peak, holding]
    objective: [time, energy]
    solver: [ipopt, nlopt, ceres, reachability]
    N: [5, 10, 15, 20, 30, 40, 50, 75, 100, 150, 200]
  exclude:
    - {solver: reachability, objective: energy}
