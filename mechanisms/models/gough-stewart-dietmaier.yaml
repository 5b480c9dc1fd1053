# Gough-Stewart platform of Dietmaier's geometry with 40 real forward-kinematics solutions.
name: gough-stewart-dietmaier
description: >
  Forward kinematics of a general Gough-Stewart platform: the leg lengths are fixed, and the
  system has isolated solutions, the assembly modes. Geometry and leg lengths of P. Dietmaier,
  "The Stewart-Gough platform of general geometry can have 40 real postures", Advances in Robot
  Kinematics: Analysis and Control, Kluwer 1998, as recalled (not copied from the paper): base
  anchors a_i in the fixed frame, platform anchors b_i in the moving frame, leg lengths l_i.
  The numbers are checked by their consequence only (bench_solver,
  BranchAndPrune/GoughStewartDietmaier, sigma 1e-4): 40 Newton-certified solution clusters,
  Newton from each reaching a distinct root with residual below 1e-13, 40 being the most a
  general platform can have; the few other clusters (6 with the default solver options, up to 14
  at sigma 1e-3) are uncertified boxes within about 3e-3 of these roots, from which Newton
  reaches none but these. Equations: the rotation R = [r11 r12 r13; r21 r22
  r23; r31 r32 r33] by (3.8)-(3.11) (columns s, t orthonormal, w = s x t), and for each leg
  |p + R b_i - a_i|^2 = l_i^2 with |R b_i| = |b_i|, i.e. p.p + 2 p.(R b_i) - 2 a_i.p - 2
  a_i.(R b_i) + |a_i|^2 + |b_i|^2 - l_i^2 = 0: 12 equations in the 12 unknowns p = (x, y, z)
  and r11..r33, mobility 0. Since a1 = b1 = 0, leg 1 reads |p| = l1 = 1, which bounds x, y, z
  in [-1, 1]. No inputs or outputs: every solution is wanted. Seed: one of the 40 solutions,
  as refined by Newton (6 decimals).
constants: {
  a2x: 1.107915,
  a3x: 0.549094, a3y: 0.756063,
  a4x: 0.735077, a4y: -0.223935, a4z: 0.525991,
  a5x: 0.514188, a5y: -0.526063, a5z: -0.368418,
  a6x: 0.590473, a6y: 0.094733, a6z: -0.205018,
  b2x: 0.542805,
  b3x: 0.956919, b3y: -0.528915,
  b4x: 0.665885, b4y: -0.353482, b4z: 1.402538,
  b5x: 0.478359, b5y: 1.158742, b5z: 0.107672,
  b6x: -0.137087, b6y: -0.235121, b6z: 0.353913,
  l1: 1, l2: 0.645275, l3: 1.086284, l4: 1.503439, l5: 1.281933, l6: 0.771071}
variables: {
  x: [-1, 1], y: [-1, 1], z: [-1, 1],
  r11: [-1, 1], r12: [-1, 1], r13: [-1, 1], r21: [-1, 1], r22: [-1, 1], r23: [-1, 1], r31: [-1, 1], r32: [-1, 1], r33: [-1, 1]}
equations:
  # Eqs. (3.8)-(3.11): columns s, t, w of R orthonormal, s x t = w
  - r11^2 + r21^2 + r31^2 = 1
  - r12^2 + r22^2 + r32^2 = 1
  - r11*r12 + r21*r22 + r31*r32 = 0
  - r21*r32 - r31*r22 = r13
  - r31*r12 - r11*r32 = r23
  - r11*r22 - r21*r12 = r33
  # legs: |p|^2 + 2 p.(R b_i) - 2 a_i.p - 2 a_i.(R b_i) + |a_i|^2 + |b_i|^2 = l_i^2
  - x^2 + y^2 + z^2 = l1^2
  - x^2 + y^2 + z^2 + 2*(x*r11 + y*r21 + z*r31)*b2x - 2*a2x*x - 2*a2x*r11*b2x + a2x^2 + b2x^2 = l2^2
  - x^2 + y^2 + z^2 + 2*(x*(r11*b3x + r12*b3y) + y*(r21*b3x + r22*b3y) + z*(r31*b3x + r32*b3y)) -
    2*(a3x*x + a3y*y) - 2*(a3x*(r11*b3x + r12*b3y) + a3y*(r21*b3x + r22*b3y))
    + a3x^2 + a3y^2 + b3x^2 + b3y^2 = l3^2
  - x^2 + y^2 + z^2 + 2*(x*(r11*b4x + r12*b4y + r13*b4z) + y*(r21*b4x + r22*b4y + r23*b4z) + z*(r31*b4x + r32*b4y + r33*b4z)) -
    2*(a4x*x + a4y*y + a4z*z) -
    2*(a4x*(r11*b4x + r12*b4y + r13*b4z) + a4y*(r21*b4x + r22*b4y + r23*b4z) + a4z*(r31*b4x + r32*b4y + r33*b4z))
    + a4x^2 + a4y^2 + a4z^2 + b4x^2 + b4y^2 + b4z^2 = l4^2
  - x^2 + y^2 + z^2 + 2*(x*(r11*b5x + r12*b5y + r13*b5z) + y*(r21*b5x + r22*b5y + r23*b5z) + z*(r31*b5x + r32*b5y + r33*b5z)) -
    2*(a5x*x + a5y*y + a5z*z) -
    2*(a5x*(r11*b5x + r12*b5y + r13*b5z) + a5y*(r21*b5x + r22*b5y + r23*b5z) + a5z*(r31*b5x + r32*b5y + r33*b5z))
    + a5x^2 + a5y^2 + a5z^2 + b5x^2 + b5y^2 + b5z^2 = l5^2
  - x^2 + y^2 + z^2 + 2*(x*(r11*b6x + r12*b6y + r13*b6z) + y*(r21*b6x + r22*b6y + r23*b6z) + z*(r31*b6x + r32*b6y + r33*b6z)) -
    2*(a6x*x + a6y*y + a6z*z) -
    2*(a6x*(r11*b6x + r12*b6y + r13*b6z) + a6y*(r21*b6x + r22*b6y + r23*b6z) + a6z*(r31*b6x + r32*b6y + r33*b6z))
    + a6x^2 + a6y^2 + a6z^2 + b6x^2 + b6y^2 + b6z^2 = l6^2
seed: {x: 0.442199, y: -0.713494, z: -0.543494, r11: 0.635109, r12: 0.772002, r13: 0.025506,
       r21: 0.328442, r22: -0.299794, r23: 0.895684, r31: 0.699116, r32: -0.560480, r33: -0.443959}
