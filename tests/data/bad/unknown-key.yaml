# Bad input: unknown top-level key `planing` (a misspelling) (not part of the equation form).
# Expected: rejected, exit code 2, one message at line 11, column 1 (1-based):
#   unknown-key.yaml:11:1: unknown key 'planing' (the key node)
name: unknown-key
variables: {yA: [-2, 2], yB: [-2, 2], xC: [-2, 2]}
equations:
  - yA^2 + xC^2 = 1
  - yB^2 + xC^2 = 1
inputs: [yA]
outputs: [yB]
planing: {start: {yA: 0.6}}
