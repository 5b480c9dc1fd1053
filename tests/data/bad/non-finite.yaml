# Bad input: the `at` point of joint D in the ground has a non-finite component (.nan).
# Expected: rejected, exit code 2, one message at line 11, column 72 (1-based):
#   non-finite.yaml:11:72: non-finite number '.nan' (the scalar)
name: non-finite
kind: planar
links: [ground, crank, coupler, rocker]
joints:
  - {name: A, type: revolute, between: [ground, crank], at: {ground: [0, 0], crank: [0, 0]}, actuated: true}
  - {name: B, type: revolute, between: [crank, coupler], at: {crank: [1, 0], coupler: [0, 0]}}
  - {name: C, type: revolute, between: [coupler, rocker], at: {coupler: [3.5, 0], rocker: [3, 0]}}
  - {name: D, type: revolute, between: [ground, rocker], at: {ground: [.nan, 0], rocker: [0, 0]}}
