description: >
  catchopt reproduce, b_init and feasibility on the report's ball (report:
  b_init = 1e-6 infeasible, 10 feasible): the exact reachability verdict and
  feasible interval of b_init, the time-optimal duration against T_catch,
  and the energy-optimal problem by Ipopt, N = 50, both torque-limit sets.
sweep:
  scenario: ../report_ball.yaml
  parameters:
    torque_limits: [peak, holding]
    solver: [reachability, ipopt]
    objective: [time, energy]
    b_init: [1e-6, 1e-4, 0.01, 0.1, 1, 2.5, 3, 10, 30, 100, 300, 1000, 3000, 10000]
  exclude:
    - {solver: reachability, objective: energy}
    - {solver: ipopt, objective: time}
