# Bad input: planar joint C gives a 3-vector for its `at` point in link coupler (planar vectors have 2).
# Expected: rejected, exit code 2, one message at line 10, column 73 (1-based):
#   wrong-vector-size.yaml:10:73: expected a vector of 2 numbers, got 3 (the flow sequence)
name: wrong-vector-size
kind: planar
links: [ground, crank, coupler, rocker]
joints:
  - {name: A, type: revolute, between: [ground, crank], at: {ground: [0, 0], crank: [0, 0]}, actuated: true}
  - {name: B, type: revolute, between: [crank, coupler], at: {crank: [1, 0], coupler: [0, 0]}}
  - {name: C, type: revolute, between: [coupler, rocker], at: {coupler: [3.5, 0, 0], rocker: [3, 0]}}
  - {name: D, type: revolute, between: [ground, rocker], at: {ground: [3, 0], rocker: [0, 0]}}
