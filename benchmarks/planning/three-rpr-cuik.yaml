# The CuikSuite's 2-DOF 3-RPR singularity-free example (examples/SingFree/3RPR.cuik), an assembly-mode change.
name: three-rpr-cuik
description: >
  Planar 3-RPR of Innocenti and Parenti-Castelli (fig. 13 of "Singularity-free evolution from
  one configuration to another in serial and fully-parallel manipulators"), as the CuikSuite
  writes it in examples/SingFree/3RPR.cuik: base joints a1 = (0, 0), a2 = (15.91, 0),
  a3 = (0, 10); platform joints b1 = (0, 0), b2 = (17.04, 0) and b3 at distance 20.84 from b1
  and 16.54 from b2; leg 1 of constant length 14.98, legs 2 and 3 actuated in [10, 40], so the
  C-space is 2-D. q_i are the leg vectors, (u, w) the platform rotation. Start and goal
  (3RPR.links) have the same leg lengths (15.38, 12): the path changes the assembly mode without
  meeting a forward singularity. The CuikSuite bounds its scaled determinant variable by
  |b| <= 0.05 (b = 0.0256 at the start, half the bound); b_max here keeps the same ratio for
  det(Phi_y): |b(q_s)| / b_max = 0.511. r = 0.75 and epsilon = 0.25 as in 3RPR_full.param,
  and alpha = acos(0.6) for the CuikSuite's default CE = 0.4 (|det(Phi_i^T Phi_j)| >= 1 - CE).
constants:
  a2x: 15.91
  a3y: 10
  b2x: 17.04
  cos1: (16.54^2 - 20.84^2 - 17.04^2)/(-2*20.84*17.04)
  b3x: 20.84*cos1
  b3y: 20.84*sqrt(1 - cos1^2)
  L1: 14.98
variables:
  L2: [10, 40]
  L3: [10, 40]
  px: [-100, 100]
  py: [-100, 100]
  q1x: [-15, 15]
  q1y: [-15, 15]
  q2x: [-40, 40]
  q2y: [-40, 40]
  q3x: [-40, 40]
  q3y: [-40, 40]
  ux: [-1, 1]
  uy: [-1, 1]
  wx: [-1, 1]
  wy: [-1, 1]
equations:
  - q1x - px = 0
  - q1y - py = 0
  - q2x - px - ux*b2x + a2x = 0
  - q2y - py - uy*b2x = 0
  - q3x - px - ux*b3x - wx*b3y = 0
  - q3y - py - uy*b3x - wy*b3y + a3y = 0
  - L1^2 - q1x^2 - q1y^2 = 0
  - L2^2 - q2x^2 - q2y^2 = 0
  - L3^2 - q3x^2 - q3y^2 = 0
  - ux^2 + uy^2 = 1
  - wx + uy = 0
  - wy - ux = 0
inputs: [L2, L3]
seed: {L2: 15.38, L3: 12.0, px: 14.67394366, py: -3.01260312, q1x: 14.67394366, q1y: -3.01260312,
       q2x: -10.317883317, q2y: 11.4055111381, q3x: -6.00062402883, q3y: -10.3919446379,
       ux: -0.532971066723, uy: 0.846133465853, wx: -0.846133465853, wy: -0.532971066723}
planning:
  start: {L2: 15.38, L3: 12.0}
  goal: {L2: 15.38, L3: 12.0}
  goal_seed: {L2: 15.38, L3: 12.0, px: -5.49566082, py: -13.93549828, q1x: -5.49566082, q1y: -13.93549828,
              q2x: -4.3847442601, q2y: -14.7417237205, q3x: 8.48748356608, q3y: -8.48307862876,
              ux: 0.998880079806, uy: -0.0473136995614, wx: 0.0473136995614, wy: 0.998880079806}
  avoid: forward
  b_max: 3.125e-6
  r: 0.75
  epsilon: 0.25
  alpha: 0.9273
  time_limit: 60
  plot: [L2, L3]
