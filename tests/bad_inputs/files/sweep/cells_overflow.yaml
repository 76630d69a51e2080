sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters:
    p0.x: {range: [1, 256, 1]}
    p1.x: {range: [1, 256, 1]}
    p2.x: {range: [1, 256, 1]}
    p3.x: {range: [1, 256, 1]}
    p4.x: {range: [1, 256, 1]}
    p5.x: {range: [1, 256, 1]}
    p6.x: {range: [1, 256, 1]}
    p7.x: {range: [1, 256, 1]}
