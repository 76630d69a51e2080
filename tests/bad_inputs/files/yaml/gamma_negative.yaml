robot: irb120
path:
  kind: cubic
  q_init: [0, 0, 0, 0, 0, 0]
  q_catch: [0.5, 0.6, -0.3, 0.3, -0.5, 0.2]
problem:
  objective: time
  N: 20
  b_init: 2.5
  gamma: -1
