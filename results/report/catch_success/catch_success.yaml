description: >
  The catch across seeded random throws: time-optimal, energy-optimal and
  time-energy motion (three weights spanning the time-energy front of
  results/pareto: gamma 0.5 near the time optimum, 3 at the knee, 20 near
  the energy optimum) compared on the same throws through the whole online
  chain of closed_loop_moving.yaml (100 Hz camera with 5 mm noise, ball
  estimator, moving catch point with path regeneration, one-sample
  actuation delay with the model predictor, reduced backend, N = 15, Ts = 4 ms), each
  throw with its own plant (masses, inertias, viscous and Coulomb friction
  scaled by seeded factors in +-10 %). `catchopt catch-study --study
  experiments/catch_success.yaml --out DIR`; results/catch_success.
catch_study:
  closed_loop: closed_loop_moving.yaml   # relative to this file
  throws: 215                            # draws; the uncatchable ones are classified, not run
  seed: 19
  mismatch: 0.10                         # plant scale factors in [0.9, 1.1]
  compare: [energy, time]                # the paired McNemar test: first against second
  variants:
    - {name: time, set: {objective: time}}
    - {name: energy, set: {objective: energy}}
    - {name: time_energy_0.5, set: {objective: time-energy, gamma: 0.5}}
    - {name: time_energy_3, set: {objective: time-energy, gamma: 3}}
    - {name: time_energy_20, set: {objective: time-energy, gamma: 20}}
    # Energy-optimal under the moving-catch-point loop as it was before the
    # catch rate was raised (docs/closed_loop.md): the report's regeneration
    # (quartic near the old path), first plan after five frames, regeneration
    # until 0.05 s before T_catch, T_catch kept between regenerations.
    - name: energy_report_loop
      set:
        loop.moving_catch_point.min_observations: 5
        loop.moving_catch_point.regeneration_min_time: 0.05
        loop.moving_catch_point.regeneration_reference: old_path
        loop.moving_catch_point.retime_target: false
    # The same at 1 kHz (Ts = 1 ms; the grid, camera and plant unchanged):
    # every controller step must fit its millisecond of CPU.
    - {name: energy_1khz, set: {objective: energy, loop.sample_time: 0.001}}
    - {name: time_1khz, set: {objective: time, loop.sample_time: 0.001}}
