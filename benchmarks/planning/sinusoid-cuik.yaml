# The sinusoid query with the CuikSuite's chart radius (examples/SingFree/simple.param: R = 0.75, E = 0.25).
name: sinusoid-cuik
description: >
  sinusoid-plan.yaml (book Sect. 5.4) with r = 0.75 instead of the book's 0.25: the chart radius
  of the CuikSuite's examples/SingFree/simple.param, whose timing (86 charts) this benchmark
  compares with. The CuikSuite writes the determinant condition as q3*sin(ts)*3*b = 1 with
  |b| <= 1, which is |det| >= 1/12 as b_max = 12 here.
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
  r: 0.75
  epsilon: 0.25
  plot: [q2, q3]
