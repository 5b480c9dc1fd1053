# Bad input: `equations:` has no value (an empty, null node, whose mark is the next key's).
# Expected: rejected, exit code 2, one message at the key, line 7, column 1:
#   empty-value.yaml:7:1: expected 'equations' as a list [a, b, ...] (the value of 'equations' is empty)
name: empty-value
constants: {L1: 1.0, L2: 1.0}
variables: {yA: [-2, 2], yB: [-2, 2], xC: [-2, 2]}
equations:
inputs: [yA]
outputs: [yB]
