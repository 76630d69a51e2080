description: >
  catchopt reproduce, feasibility against N on the report's ball (report:
  N = 15 infeasible, N = 50 feasible): the exact reachability verdict per N
  (time-optimal, reachability backend) and the energy-optimal problem by
  Ipopt, both torque-limit sets, b_init = 2.5.
sweep:
  scenario: ../report_ball.yaml
  parameters:
    torque_limits: [peak, holding]
    solver: [reachability, ipopt]
    objective: [time, energy]
    N: [5, 10, 15, 20, 30, 50, 75, 100, 150, 200]
  exclude:
    - {solver: reachability, objective: energy}
    - {solver: ipopt, objective: time}
