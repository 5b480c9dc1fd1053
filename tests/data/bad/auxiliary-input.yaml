# Bad input: the input yA is also listed as auxiliary (an actuated coordinate is not a helper variable).
# Expected: rejected, exit code 2, one message at the 'auxiliary' list: 'yA' is an input or an output,
# so it cannot be auxiliary.
name: auxiliary-input
variables: {yA: [-2, 2], yB: [-2, 2], xC: [-2, 2]}
equations:
  - yA^2 + xC^2 = 1
  - yB^2 + xC^2 = 1
inputs: [yA]
outputs: [yB]
auxiliary: [yA]
