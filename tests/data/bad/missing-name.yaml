# Bad input: the required key `name` is missing.
# Expected: rejected, exit code 2, one message at line 4, column 1 (1-based):
#   missing-name.yaml:4:1: missing required key 'name' (the start of the top-level mapping)
description: A valid three-slider file, except that the required key name is missing.
variables: {yA: [-2, 2], yB: [-2, 2], xC: [-2, 2]}
equations:
  - yA^2 + xC^2 = 1
  - yB^2 + xC^2 = 1
inputs: [yA]
outputs: [yB]
