description: >
  Path choice against thermal energy (beyond the report; it says "the
  choice of path will definitely influence the total thermal energy"): on
  the report's ball and 50 seeded random throws, the energy-optimal E and T
  of each joint path from rest at q = 0 to the throw's catch configuration:
  the cubic with five pairs of tangent factors, the report's quartic (two
  start tangents), the path-smoothing heuristic over a grid of its weights
  (w_g 0.001 .. 1, w_a 0.001 and 0.1, w_d = 1), and waypoint paths through
  3 and 5 points of the smoothing optimum at its default weights. The
  defaults of the toolkit (speed limits, the safe discretization, viscous
  friction, rotor inertia), the conic backend, N = 50, T <= the ball's
  flight time, starting from rest (b_init = 0). Run by
  `catchopt reproduce --only path_energy` (results/path_energy,
  scripts/make_study_results.sh); `catchopt sweep` runs it as well.
robot: irb120
ball:
  position: [2, 0, 0]
  velocity: [-3.15, 0, 2.86]
path:
  kind: cubic
  q_init: [0, 0, 0, 0, 0, 0]
  tangent_factors: [0.5, 1.5]
problem:
  N: 50
  b_init: 0          # from rest: every path starts with the arm at rest
  b_end: 0
  t_catch: ball
  objective: energy
  torque_limits: peak
solver: conic
sweep:
  combine: product
  parameters:
    # the throw: the report's ball, then seeded random catchable throws
    # (experiments/random_catch.yaml's distribution)
    ball:
      - "{position: [2, 0, 0], velocity: [-3.15, 0, 2.86]}"
      - "{random_seed: 1}"
      - "{random_seed: 2}"
      - "{random_seed: 3}"
      - "{random_seed: 4}"
      - "{random_seed: 5}"
      - "{random_seed: 6}"
      - "{random_seed: 7}"
      - "{random_seed: 8}"
      - "{random_seed: 9}"
      - "{random_seed: 10}"
      - "{random_seed: 11}"
      - "{random_seed: 12}"
      - "{random_seed: 13}"
      - "{random_seed: 14}"
      - "{random_seed: 15}"
      - "{random_seed: 16}"
      - "{random_seed: 17}"
      - "{random_seed: 18}"
      - "{random_seed: 19}"
      - "{random_seed: 20}"
      - "{random_seed: 21}"
      - "{random_seed: 22}"
      - "{random_seed: 23}"
      - "{random_seed: 24}"
      - "{random_seed: 25}"
      - "{random_seed: 26}"
      - "{random_seed: 27}"
      - "{random_seed: 28}"
      - "{random_seed: 29}"
      - "{random_seed: 30}"
      - "{random_seed: 31}"
      - "{random_seed: 32}"
      - "{random_seed: 33}"
      - "{random_seed: 34}"
      - "{random_seed: 35}"
      - "{random_seed: 36}"
      - "{random_seed: 37}"
      - "{random_seed: 38}"
      - "{random_seed: 39}"
      - "{random_seed: 40}"
      - "{random_seed: 41}"
      - "{random_seed: 42}"
      - "{random_seed: 43}"
      - "{random_seed: 44}"
      - "{random_seed: 45}"
      - "{random_seed: 46}"
      - "{random_seed: 47}"
      - "{random_seed: 48}"
      - "{random_seed: 49}"
      - "{random_seed: 50}"
    # the joint path from q_init = 0 to the throw's catch configuration
    path:
      - "{kind: cubic, q_init: [0, 0, 0, 0, 0, 0], tangent_factors: [0.5, 1.5]}"
      - "{kind: cubic, q_init: [0, 0, 0, 0, 0, 0], tangent_factors: [1, 1]}"
      - "{kind: cubic, q_init: [0, 0, 0, 0, 0, 0], tangent_factors: [1.5, 0.5]}"
      - "{kind: cubic, q_init: [0, 0, 0, 0, 0, 0], tangent_factors: [0.5, 0.5]}"
      - "{kind: cubic, q_init: [0, 0, 0, 0, 0, 0], tangent_factors: [1.5, 1.5]}"
      - "{kind: quartic, q_init: [0, 0, 0, 0, 0, 0], tangent_factors: [0.5, 1.5]}"
      - "{kind: quartic, q_init: [0, 0, 0, 0, 0, 0], tangent_factors: [1, 1]}"
      - "{kind: smooth, q_init: [0, 0, 0, 0, 0, 0], weight_gravity: 0.001, weight_velocity: 1, weight_acceleration: 0.001}"
      - "{kind: smooth, q_init: [0, 0, 0, 0, 0, 0], weight_gravity: 0.001, weight_velocity: 1, weight_acceleration: 0.1}"
      - "{kind: smooth, q_init: [0, 0, 0, 0, 0, 0], weight_gravity: 0.01, weight_velocity: 1, weight_acceleration: 0.001}"
      - "{kind: smooth, q_init: [0, 0, 0, 0, 0, 0], weight_gravity: 0.01, weight_velocity: 1, weight_acceleration: 0.1}"
      - "{kind: smooth, q_init: [0, 0, 0, 0, 0, 0], weight_gravity: 0.1, weight_velocity: 1, weight_acceleration: 0.001}"
      - "{kind: smooth, q_init: [0, 0, 0, 0, 0, 0], weight_gravity: 0.1, weight_velocity: 1, weight_acceleration: 0.1}"
      - "{kind: smooth, q_init: [0, 0, 0, 0, 0, 0], weight_gravity: 1, weight_velocity: 1, weight_acceleration: 0.001}"
      - "{kind: smooth, q_init: [0, 0, 0, 0, 0, 0], weight_gravity: 1, weight_velocity: 1, weight_acceleration: 0.1}"
      - "{kind: smooth, q_init: [0, 0, 0, 0, 0, 0], weight_gravity: 0.01, weight_velocity: 1, weight_acceleration: 0.001, waypoint_count: 3}"
      - "{kind: smooth, q_init: [0, 0, 0, 0, 0, 0], weight_gravity: 0.01, weight_velocity: 1, weight_acceleration: 0.001, waypoint_count: 5}"
