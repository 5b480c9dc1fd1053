# Bad input: a constant named like a joint (A), whose coordinate the name would then mean twice.
# Expected: rejected, exit code 2, one message at line 5, column 13 (1-based).
#   constant-joint-name.yaml:5:13
name: constant-joint-name
constants: {A: 0.5, lAD: 3.0, lAB: 1.0, lBC: 3.5, lDC: 3.0}
kind: planar
links: [ground, crank, coupler, rocker]
joints:
  - {name: A, type: revolute, between: [ground, crank], at: {ground: [0, 0], crank: [0, 0]}, actuated: true}
  - {name: B, type: revolute, between: [crank, coupler], at: {crank: [lAB, 0], coupler: [0, 0]}}
  - {name: C, type: revolute, between: [coupler, rocker], at: {coupler: [lBC, 0], rocker: [lDC, 0]}}
  - {name: D, type: revolute, between: [ground, rocker], at: {ground: [lAD, 0], rocker: [0, 0]}}
seed: {A: 1.0472, B: -0.3964, C: 0.8250, D: 1.4758}
