# The sinusoid query as the CuikSuite writes it (examples/SingFree/simple.cuik and simple.param).
name: sinusoid-cuik
description: >
  The surface of sinusoid-plan.yaml (book Sect. 5.4) in the CuikSuite's own equations, so that
  its timing (86 charts) compares like with like: the variables q1, q2, q3, ts and the
  determinant variable b of examples/SingFree/simple.cuik, with its ranges, and the equations
  q1 = s*cos(ts), ts = a*q2^2 + a*q3^2, q3*sin(ts)*3*b = 1 with |b| <= 1. Here the first
  equation is multiplied by 12: the determinant Singularis forms, det(Phi_y) over y = (q3, ts),
  is then exactly the CuikSuite's 3*q3*sin(ts), so b and its bound b_max = 1 are the CuikSuite's
  and the manifold is the same point set in the same coordinates. Parameters of simple.param
  and the CuikSuite's defaults (share/CuikSuite/default.param): R = 0.75, E = 0.25, and CE = 0.4,
  its bound on neighbouring tangent spaces |det(Phi_i^T Phi_j)| >= 1 - CE, which is alpha =
  acos(0.6) here. Start and goal of simple.links.
constants: {a: 0.25, s: 0.5, d1: 20, l: 8*pi}
variables: {q1: [-2, 2], q2: [-d1, d1], q3: [-d1, d1], ts: [0, l]}
equations:
  - 12*(q1 - s*cos(ts)) = 0
  - ts - a*q2^2 - a*q3^2 = 0
inputs: [q1, q2]
seed: {q1: -0.0001, q2: -4.325, q3: -0.378, ts: 4.71216}
planning:
  start: {q2: -4.325, q3: -0.378}
  goal: {q2: 4.325, q3: -0.378}
  avoid: forward
  b_max: 1
  r: 0.75
  epsilon: 0.25
  alpha: 0.9273
  plot: [q2, q3]
