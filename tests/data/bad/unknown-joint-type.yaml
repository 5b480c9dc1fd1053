# Bad input: joint D has an unknown type `cylindrical` (planar joints: revolute | prismatic).
# Expected: rejected, exit code 2, one message at line 11, column 21 (1-based):
#   unknown-joint-type.yaml:11:21: joint 'D': unknown joint type 'cylindrical' (the type value)
name: unknown-joint-type
kind: planar
links: [ground, crank, coupler, rocker]
joints:
  - {name: A, type: revolute, between: [ground, crank], at: {ground: [0, 0], crank: [0, 0]}, actuated: true}
  - {name: B, type: revolute, between: [crank, coupler], at: {crank: [1, 0], coupler: [0, 0]}}
  - {name: C, type: revolute, between: [coupler, rocker], at: {coupler: [3.5, 0], rocker: [3, 0]}}
  - {name: D, type: cylindrical, between: [ground, rocker], at: {ground: [3, 0], rocker: [0, 0]}}
