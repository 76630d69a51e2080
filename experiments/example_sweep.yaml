description: >
  A small example sweep (8 cells, the examples of docs/cli.md): the report's comparison of time- against
  energy-optimal motion on the reference scenario (N = 50, b_init = 2.5,
  T_catch = 0.6 s), for both torque-limit sets, solved by Ipopt and, for the
  time-optimal problem, by the exact reachability backend; every result
  verified and checked against the reachability oracle.
sweep:
  scenario: reference.yaml
  parameters:
    torque_limits: [peak, holding]
    objective: [time, energy]
    solver: [ipopt, reachability, ceres]
  exclude:
    - {solver: reachability, objective: energy}
    - {solver: ceres, objective: time}
