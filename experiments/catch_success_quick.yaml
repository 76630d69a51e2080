description: >
  The quick variant of catch_success.yaml (catchopt reproduce --quick and the
  test suite): the same chain, variants and seed on 8 throws.
catch_study:
  closed_loop: closed_loop_moving.yaml
  throws: 8
  seed: 19
  mismatch: 0.10
  compare: [energy, time]
  variants:
    - {name: time, set: {objective: time}}
    - {name: energy, set: {objective: energy}}
    - {name: time_energy_0.5, set: {objective: time-energy, gamma: 0.5}}
    - {name: time_energy_3, set: {objective: time-energy, gamma: 3}}
    - {name: time_energy_20, set: {objective: time-energy, gamma: 20}}
    - {name: energy_1khz, set: {objective: energy, loop.sample_time: 0.001}}
