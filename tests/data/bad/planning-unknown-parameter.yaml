# Bad input: a planner parameter that atlas_astar does not declare, which `check` sets as `plan` does.
# Expected: rejected, exit code 2, one message at line 24, column 16 (1-based): the name.
# Singularity-free planning on the sinusoidal surface (book Sect. 5.4, Fig. 5.6).
name: sinusoid-plan
description: >
  The sinusoidal C-space of sinusoid.yaml (q1 - alpha*cos(beta*(q2^2 + q3^2)) = 0, q1 and q2
  actuated) with the planning query of Sect. 5.4 in the CUIK Suite's version: q_s = (0, -4.325,
  -0.378) to q_g = (0, 4.325, -0.378), both on q2^2 + q3^2 = 6*pi where |b| = 10.6; b_max = 12,
  r = 0.25 and 0.25 for the second, unnamed parameter, read as epsilon (method.md 4.4). Planning
  on M goes around the ring k = 1 inside the band between the rings; planning on C (avoid: none)
  returns the shortest path, which crosses the ring twice.
constants: {alpha: 0.5, beta: 0.25}
variables: {q1: [-1, 1], q2: [-5, 5], q3: [-5, 5]}
equations:
  - q1 - alpha*cos(beta*(q2^2 + q3^2)) = 0
inputs: [q1, q2]
seed: {q1: -0.0001, q2: -4.325, q3: -0.378}
planning:
  start: {q2: -4.325, q3: -0.378}
  goal: {q2: 4.325, q3: -0.378}
  avoid: forward
  b_max: 12
  r: 0.25
  parameters: {range: 0.5}
  epsilon: 0.25
  plot: [q2, q3]
