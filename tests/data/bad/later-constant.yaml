# Bad input: constant `L1` uses `L2`, which is defined after it (constants are read in order).
# Expected: rejected, exit code 2, one message at line 6, column 10 (the column of L2 in the expression):
#   later-constant.yaml:6:10: in constant 'L1' '2*L2': unknown symbol 'L2': it is defined later, at line 7, ...
name: later-constant
constants:
  L1: "2*L2"
  L2: 0.5
variables: {yA: [-2, 2], yB: [-2, 2], xC: [-2, 2]}
equations:
  - yA^2 + xC^2 = L1^2
  - yB^2 + xC^2 = L2^2
inputs: [yA]
outputs: [yB]
