# Bad input: joint B refers to link `couplr`, which is not in `links` (typo for coupler).
# Expected: rejected, exit code 2, one message at line 9, column 48 (1-based):
#   unknown-link.yaml:9:48: joint 'B' refers to link 'couplr', which is not in 'links' (the between entry)
name: unknown-link
kind: planar
links: [ground, crank, coupler, rocker]
joints:
  - {name: A, type: revolute, between: [ground, crank], at: {ground: [0, 0], crank: [0, 0]}, actuated: true}
  - {name: B, type: revolute, between: [crank, couplr], at: {crank: [1, 0], couplr: [0, 0]}}
  - {name: C, type: revolute, between: [coupler, rocker], at: {coupler: [3.5, 0], rocker: [3, 0]}}
  - {name: D, type: revolute, between: [ground, rocker], at: {ground: [3, 0], rocker: [0, 0]}}
