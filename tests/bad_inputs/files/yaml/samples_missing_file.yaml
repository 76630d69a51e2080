robot: irb120
path:
  kind: samples
  file: nosuch.csv
problem:
  objective: time
  N: 20
  b_init: 2.5
