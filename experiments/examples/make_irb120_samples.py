#!/usr/bin/env python3
"""Writes irb120_samples.csv, the dense q(s) table of irb120_samples.yaml.

q_j(s) = a_j + (b_j - a_j) s + c_j sin(pi s), s = k / 100, k = 0..100: the
straight joint-space line from a to b with a bump c that lifts the arm
(joints 2 and 3) over an obstacle halfway. Run from this folder:
    python3 make_irb120_samples.py > irb120_samples.csv
"""
import math

A = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
B = [0.8, 0.7, -0.3, 0.2, -0.8, 0.3]
C = [0.0, -0.3, -0.4, 0.0, 0.2, 0.0]
COUNT = 101

print("# q_j(s) = a_j + (b_j - a_j) s + c_j sin(pi s), written by make_irb120_samples.py")
print("s," + ",".join(f"q{j + 1}" for j in range(6)))
for k in range(COUNT):
    s = k / (COUNT - 1)
    q = [a + (b - a) * s + c * math.sin(math.pi * s) for a, b, c in zip(A, B, C)]
    print(f"{s:.17g}," + ",".join(f"{v:.17g}" for v in q))
