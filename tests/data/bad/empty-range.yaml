# Bad input: variable xC has the empty range [1, 1] (the lower bound must be below the upper bound).
# Expected: rejected, exit code 2, one message at line 5, column 43 (1-based):
#   empty-range.yaml:5:43: empty range [1, 1] for variable 'xC' (the range sequence)
name: empty-range
variables: {yA: [-2, 2], yB: [-2, 2], xC: [1, 1]}
equations:
  - yA^2 + xC^2 = 1
  - yB^2 + xC^2 = 1
inputs: [yA]
outputs: [yB]
