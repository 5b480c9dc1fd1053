# Gough-Stewart platform, equation form of Eqs. (3.31)-(3.32) and (3.8)-(3.11) (book Sect. 3.5.2).
name: gough-stewart
description: >
  Gough-Stewart platform of Sect. 3.5.2 (Fig. 3.11) in the book's own equation form: (3.31) r_P
  = p1_i + d_i u_i - R p2_i for the six legs (18 equations), (3.32) |u_i| = 1 (6 equations) and
  (3.8)-(3.11) for the platform rotation R = [r11 r12 r13; r21 r22 r23; r31 r32 r33] (6
  equations): 30 equations in 36 variables (x, y, z = r_P; r11..r33; leg lengths d1..d6; unit
  leg vectors u_i = (u_ix, u_iy, u_iz)), mobility 6. Inputs d1..d6; no outputs, because the book
  computes only the forward singularities of this model (J^T lambda = 0 with J the 6x6 matrix of
  leg lines, Eq. (3.36)). Geometry: magnitudes of Table 3.3 (Li et al. [23]), in mm, base
  anchors A_i = p1_i in F1 and platform anchors B_i = p2_i in F2. Values chosen here, because
  they are lost: (1) all x and y signs, taken from the 3-fold symmetric pattern reconstructed
  for Table 4.2 (method.md 3.7.2), whose magnitudes Table 3.3 perturbs leg by leg; (2) all z
  components taken positive, as printed; (3) leg 1, taken equal to leg 1 of Table 4.2 (itself
  restored by symmetry; p1_1 = (-92.58, 99.64, 23.10), p2_1 = (-30.00, 73.00, 37.10)); (4) the
  search box: positions in [-1000, 1000] mm, leg lengths in [0, 2000] mm (every length reachable
  in that position box), r_ij and u_i components in [-1, 1]. Seed: R = I, r_P = (0, 0, 100) mm
  (inside the [-100, 100] position range of Fig. 3.13), leg lengths and leg directions computed.
constants: {
  A1x: -92.58, A1y: 99.64, A1z: 23.10, B1x: -30.00, B1y: 73.00, B1z: 37.10,
  A2x: -132.58, A2y: 30.36, A2z: 28.45, B2x: -78.22, B2y: -10.52, B2z: 23.00,
  A3x: -40.00, A3y: -120.00, A3z: 31.18, B3x: -48.22, B3y: -62.48, B3z: 33.60,
  A4x: 46.00, A4y: -130.00, A4z: 3.10, B4x: 44.22, B4y: -56.48, B4z: 25.50,
  A5x: 130.00, A5y: 23.36, A5z: 13.48, B5x: 70.22, B5y: -20.52, B5z: 34.10,
  A6x: 82.58, A6y: 89.77, A6z: 8.76, B6x: 34.00, B6y: 45.00, B6z: 39.00}
variables: {
  x: [-1000, 1000], y: [-1000, 1000], z: [-1000, 1000],
  r11: [-1, 1], r12: [-1, 1], r13: [-1, 1], r21: [-1, 1], r22: [-1, 1], r23: [-1, 1], r31: [-1, 1], r32: [-1, 1], r33: [-1, 1],
  d1: [0, 2000], d2: [0, 2000], d3: [0, 2000], d4: [0, 2000], d5: [0, 2000], d6: [0, 2000],
  u1x: [-1, 1], u1y: [-1, 1], u1z: [-1, 1],
  u2x: [-1, 1], u2y: [-1, 1], u2z: [-1, 1],
  u3x: [-1, 1], u3y: [-1, 1], u3z: [-1, 1],
  u4x: [-1, 1], u4y: [-1, 1], u4z: [-1, 1],
  u5x: [-1, 1], u5y: [-1, 1], u5z: [-1, 1],
  u6x: [-1, 1], u6y: [-1, 1], u6z: [-1, 1]}
equations:
  # Eq. (3.31), leg i, one line per component: r_P + R p2_i = p1_i + d_i u_i
  - x + r11*B1x + r12*B1y + r13*B1z = A1x + d1*u1x
  - y + r21*B1x + r22*B1y + r23*B1z = A1y + d1*u1y
  - z + r31*B1x + r32*B1y + r33*B1z = A1z + d1*u1z
  - x + r11*B2x + r12*B2y + r13*B2z = A2x + d2*u2x
  - y + r21*B2x + r22*B2y + r23*B2z = A2y + d2*u2y
  - z + r31*B2x + r32*B2y + r33*B2z = A2z + d2*u2z
  - x + r11*B3x + r12*B3y + r13*B3z = A3x + d3*u3x
  - y + r21*B3x + r22*B3y + r23*B3z = A3y + d3*u3y
  - z + r31*B3x + r32*B3y + r33*B3z = A3z + d3*u3z
  - x + r11*B4x + r12*B4y + r13*B4z = A4x + d4*u4x
  - y + r21*B4x + r22*B4y + r23*B4z = A4y + d4*u4y
  - z + r31*B4x + r32*B4y + r33*B4z = A4z + d4*u4z
  - x + r11*B5x + r12*B5y + r13*B5z = A5x + d5*u5x
  - y + r21*B5x + r22*B5y + r23*B5z = A5y + d5*u5y
  - z + r31*B5x + r32*B5y + r33*B5z = A5z + d5*u5z
  - x + r11*B6x + r12*B6y + r13*B6z = A6x + d6*u6x
  - y + r21*B6x + r22*B6y + r23*B6z = A6y + d6*u6y
  - z + r31*B6x + r32*B6y + r33*B6z = A6z + d6*u6z
  # Eq. (3.32): unit leg vectors
  - u1x^2 + u1y^2 + u1z^2 = 1
  - u2x^2 + u2y^2 + u2z^2 = 1
  - u3x^2 + u3y^2 + u3z^2 = 1
  - u4x^2 + u4y^2 + u4z^2 = 1
  - u5x^2 + u5y^2 + u5z^2 = 1
  - u6x^2 + u6y^2 + u6z^2 = 1
  # Eqs. (3.8)-(3.11): columns s, t, w of R orthonormal, s x t = w
  - r11^2 + r21^2 + r31^2 = 1
  - r12^2 + r22^2 + r32^2 = 1
  - r11*r12 + r21*r22 + r31*r32 = 0
  - r21*r32 - r31*r22 = r13
  - r31*r12 - r11*r32 = r23
  - r11*r22 - r21*r12 = r33
inputs: [d1, d2, d3, d4, d5, d6]
seed: {
  x: 0.0, y: 0.0, z: 100.0,
  r11: 1.0, r12: 0.0, r13: 0.0, r21: 0.0, r22: 1.0, r23: 0.0, r31: 0.0, r32: 0.0, r33: 1.0,
  d1: 132.7477, d2: 116.4727, d3: 117.7539, d4: 142.7940, d5: 141.5920, d6: 146.0371,
  u1x: 0.4714, u1y: -0.2007, u1z: 0.8588,
  u2x: 0.4667, u2y: -0.3510, u2z: 0.8118,
  u3x: -0.0698, u3y: 0.4885, u3z: 0.8698,
  u4x: -0.0125, u4y: 0.5149, u4z: 0.8572,
  u5x: -0.4222, u5y: -0.3099, u5z: 0.8519,
  u6x: -0.3327, u6y: -0.3066, u6z: 0.8918}
