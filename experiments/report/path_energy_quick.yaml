description: >
  The quick variant of experiments/path_energy.yaml (catchopt reproduce
  --quick, and the test suite): the report's ball and two random throws,
  the default cubic, one other cubic, the quartic, the smoothing heuristic at
  its default weights and the waypoint path through 3 of its points.
sweep:
  scenario: ../path_energy.yaml
  combine: product
  parameters:
    # the throw: the report's ball, then seeded random catchable throws
    # (experiments/random_catch.yaml's distribution)
    ball:
      - "{position: [2, 0, 0], velocity: [-3.15, 0, 2.86]}"
      - "{random_seed: 1}"
      - "{random_seed: 2}"
    # the joint path from q_init = 0 to the throw's catch configuration
    path:
      - "{kind: cubic, q_init: [0, 0, 0, 0, 0, 0], tangent_factors: [0.5, 1.5]}"
      - "{kind: cubic, q_init: [0, 0, 0, 0, 0, 0], tangent_factors: [1, 1]}"
      - "{kind: quartic, q_init: [0, 0, 0, 0, 0, 0], tangent_factors: [0.5, 1.5]}"
      - "{kind: smooth, q_init: [0, 0, 0, 0, 0, 0], weight_gravity: 0.01, weight_velocity: 1, weight_acceleration: 0.001}"
      - "{kind: smooth, q_init: [0, 0, 0, 0, 0, 0], weight_gravity: 0.01, weight_velocity: 1, weight_acceleration: 0.001, waypoint_count: 3}"
