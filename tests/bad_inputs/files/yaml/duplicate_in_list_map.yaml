robot: irb120
sweep:
  parameters:
    N: [10, 20]
    N: [30]
