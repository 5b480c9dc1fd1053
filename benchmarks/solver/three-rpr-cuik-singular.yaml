# The CuikSuite's hand-written singular curve of its 2-DOF 3-RPR (examples/SingFree/3RPR_sing.cuik).
name: three-rpr-cuik-singular
description: >
  The system the CuikSuite solves for the forward singularity curve of the planar 3-RPR of
  Innocenti and Parenti-Castelli (fig. 13 of "Singularity-free evolution from one configuration
  to another in serial and fully-parallel manipulators"), transcribed equation by equation from
  examples/SingFree/3RPR_sing.cuik for the branch-and-prune comparison of bench_solver: the
  assembly equations of three-rpr-cuik.yaml (../planning), the moments r_i = a_i x q_i of the
  legs about the origin, and the determinant of the screw-based Jacobian of the forward
  kinematics written as a cubic, equal to ka*a with a*kb = 0. Only differences: r1's range is
  [0, 0] there (a1 = 0), which Singularis does not accept as a range, so it is [-1, 1] here; the
  equation r1 = 0 fixes it either way. The CuikSuite eliminates r1, r2, r3 and a by its linear
  simplification before solving, so its box size sigma leaves them out: 'auxiliary' does the
  same here. Solve with: singularis singularities three-rpr-cuik-singular.yaml --set cspace
  --sigma 0.1 --out boxes.json.
constants:
  a1x: 0
  a1y: 0
  a2x: 15.91
  a2y: 0
  a3x: 0
  a3y: 10
  ma1: a1x^2 + a1y^2
  ma2: a2x^2 + a2y^2
  ma3: a3x^2 + a3y^2
  b1x: 0
  b1y: 0
  b2x: 17.04
  b2y: 0
  cos1: (16.54^2 - 20.84^2 - 17.04^2)/(-2*20.84*17.04)
  b3x: 20.84*cos1
  b3y: 20.84*sqrt(1 - cos1^2)
  L1: 14.98
  q1_lim: 15
  q2_lim: 40
  q3_lim: 40
  mq1_max: 2*q1_lim^2
  mq2_max: 2*q2_lim^2
  mq3_max: 2*q3_lim^2
  ka: 100000
  kb: 100
variables:
  L2: [10, 40]
  L3: [10, 40]
  px: [-100, 100]
  py: [-100, 100]
  q1x: [-q1_lim, q1_lim]
  q1y: [-q1_lim, q1_lim]
  q2x: [-q2_lim, q2_lim]
  q2y: [-q2_lim, q2_lim]
  q3x: [-q3_lim, q3_lim]
  q3y: [-q3_lim, q3_lim]
  ux: [-1, 1]
  uy: [-1, 1]
  wx: [-1, 1]
  wy: [-1, 1]
  r1: [-1, 1]
  r2: [-ma2*mq2_max, ma2*mq2_max]
  r3: [-ma3*mq3_max, ma3*mq3_max]
  a: [-1, 1]
equations:
  - q1x - px - ux*b1x - wx*b1y + a1x = 0
  - q1y - py - uy*b1x - wy*b1y + a1y = 0
  - q2x - px - ux*b2x - wx*b2y + a2x = 0
  - q2y - py - uy*b2x - wy*b2y + a2y = 0
  - q3x - px - ux*b3x - wx*b3y + a3x = 0
  - q3y - py - uy*b3x - wy*b3y + a3y = 0
  - L1^2 - q1x^2 - q1y^2 = 0
  - L2^2 - q2x^2 - q2y^2 = 0
  - L3^2 - q3x^2 - q3y^2 = 0
  - ux^2 + uy^2 = 1
  - wx + uy = 0
  - wy - ux = 0
  - r1 + a1x*q1y - a1y*q1x = 0
  - r2 + a2x*q2y - a2y*q2x = 0
  - r3 + a3x*q3y - a3y*q3x = 0
  - q1x*q2y*r3 + q1y*q3x*r2 + q2x*q3y*r1 - q3x*q2y*r1 - q1y*q2x*r3 - q1x*q3y*r2 - ka*a = 0
  - a*kb = 0
auxiliary: [r1, r2, r3, a]
