# Bad input: prismatic joint S has a zero axis vector [0, 0].
# Expected: rejected, exit code 2, one message at line 11, column 112 (1-based):
#   zero-axis.yaml:11:112: joint 'S': axis must be a non-zero vector (the axis sequence)
name: zero-axis
kind: planar
links: [ground, crank, rod, slider]
joints:
  - {name: A, type: revolute, between: [ground, crank], at: {ground: [0, 0], crank: [0, 0]}, actuated: true}
  - {name: B, type: revolute, between: [crank, rod], at: {crank: [1, 0], rod: [0, 0]}}
  - {name: C, type: revolute, between: [rod, slider], at: {rod: [3, 0], slider: [0, 0]}}
  - {name: S, type: prismatic, between: [ground, slider], at: {ground: [0, 0], slider: [0, 0]}, axis: {ground: [0, 0]}}
