description: >
  Grid size on the report's ball (experiments/report_ball.yaml: thrown from
  (2, 0, 0) m with (-3.15, 0, 2.86) m/s): feasibility, objective, T, E and
  solve time against N per backend and objective (report: N = 15
  infeasible, N = 50 feasible), for b_init = 2.5 and both torque-limit sets.
sweep:
  scenario: report_ball.yaml
  parameters:
    # These four give the report's torque-only problem (torque limits at
    # interval midpoints only, no joint speed limits, Coulomb friction only,
    # no rotor inertia), on which results/grid_size_ball was made; without them the
    # sweep solves the defaults (docs/formulation.md).
    velocity_limits: [false]
    discretization: [midpoint]
    friction: [coulomb]
    armature: [none]
    torque_limits: [peak, holding]
    objective: [time, energy]
    solver: [ipopt, ceres, reachability]
    N: [5, 10, 15, 20, 30, 50, 75, 100, 150, 200]
  exclude:
    - {solver: reachability, objective: energy}
