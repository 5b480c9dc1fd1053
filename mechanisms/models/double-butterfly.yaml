# Planar double-butterfly linkage with two prismatic bars (book Sect. 4.5.1, Fig. 4.7).
name: double-butterfly
description: >
  Planar 8-link double-butterfly linkage of Sect. 4.5.1 (Fig. 4.7): ground triangle (a0, b0),
  triangles 1, 2 and 6 (sides a_i, b_i, angle beta_i), fixed bars l3, l4 and variable-length
  bars l5, l7. Angles th1..th7 are measured from the X axis; O is the ground vertex from which
  b0 runs along +X. Equations: the three loop equations of method.md 3.7.1 (six scalar
  equations, signs reconstructed and checked with checks/butterfly.py) and the output point P
  (apex of triangle 2): 8 equations in 11 unknowns, mobility 3. The beta_i are written exactly
  as 3-4-5 and 5-12-13 triangle angles (cos beta0 = cos beta6 = 0.8, cos beta1 = 12/13, cos
  beta2 = 0.6), the book printing 36.87, 22.62, 53.13 and 36.87 degrees. Values chosen here,
  because they are lost: the ranges of l5 and l7, [10, 14] and [9, 13], bracketing the CUIK
  Suite bar lengths 12 (l5) and 11 (l7). In this equation form they are search-box bounds, not
  joint limits: the limit equations (4.14) of the book are not included, so limit-induced
  boundaries are not part of the singularity set W. Inputs chosen here (the book fixes none;
  mobility 3): l5, l7 and th7 (the ground angle of bar l7). No outputs: the task coordinates x,
  y are only two, while outputs would have to number 3. Angle ranges [-pi, pi]; x in [-6, 32], y
  in [-19, 19] (bounds from the bar lengths). Seed: l5 = 12, l7 = 11, an assembly found
  numerically.
constants: {a0: 7, a1: 7, a2: 5, b0: 13, b1: 6, b2: 3, l3: 7, l4: 9, a6: 3, b6: 2,
            cb0: 0.8, sb0: 0.6, cb1: "12/13", sb1: "5/13", cb2: 0.6, sb2: 0.8, cb6: 0.8, sb6: 0.6}
variables: {th1: [-pi, pi], th2: [-pi, pi], th3: [-pi, pi], th4: [-pi, pi], th5: [-pi, pi],
            th6: [-pi, pi], th7: [-pi, pi], l5: [10, 14], l7: [9, 13], x: [-6, 32], y: [-19, 19]}
equations:
  # loop 1: out through l7, back through l4
  - l7*cos(th7) + b2*(cos(th2)*cb2 - sin(th2)*sb2) - l4*cos(th4) - a6*cos(th6) + a0*cb0 = 0
  - l7*sin(th7) + b2*(sin(th2)*cb2 + cos(th2)*sb2) - l4*sin(th4) - a6*sin(th6) - a0*sb0 = 0
  # loop 2: out through l7, back through l5
  - l7*cos(th7) + a2*cos(th2) + a1*cos(th1) - l5*cos(th5) + b0 = 0
  - l7*sin(th7) + a2*sin(th2) + a1*sin(th1) - l5*sin(th5) = 0
  # loop 3: out through l7, back through l3
  - l7*cos(th7) + a2*cos(th2) + b1*(cos(th1)*cb1 - sin(th1)*sb1) - l3*cos(th3) - b6*(cos(th6)*cb6 - sin(th6)*sb6) + a0*cb0 = 0
  - l7*sin(th7) + a2*sin(th2) + b1*(sin(th1)*cb1 + cos(th1)*sb1) - l3*sin(th3) - b6*(sin(th6)*cb6 + cos(th6)*sb6) - a0*sb0 = 0
  # output point P, apex of triangle 2
  - x = b0 + l7*cos(th7) + a2*cos(th2)
  - y = l7*sin(th7) + a2*sin(th2)
inputs: [l5, l7, th7]
seed: {th1: -0.3172, th2: 1.1211, th3: -0.6182, th4: -1.9954, th5: -0.1846, th6: 2.3457,
       th7: -2.7180, l5: 12.0, l7: 11.0, x: 5.1455, y: -0.0185}
