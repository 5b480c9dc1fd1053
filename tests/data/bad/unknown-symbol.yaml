# Bad input: the second equation uses `L3`, which is neither a constant nor a variable (L1, L2 exist).
# Expected: rejected, exit code 2, one message at line 9, column 19 (1-based):
#   unknown-symbol.yaml:9:19: unknown symbol 'L3' (column of L3 inside the equation; the scalar itself starts at column 5)
name: unknown-symbol
constants: {L1: 1.0, L2: 1.0}
variables: {yA: [-2, 2], yB: [-2, 2], xC: [-2, 2]}
equations:
  - yA^2 + xC^2 = L1^2
  - yB^2 + xC^2 = L3^2
inputs: [yA]
outputs: [yB]
