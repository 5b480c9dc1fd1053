# Expected error at 7:1: key 'equations' is given twice in a mechanism file.
name: three-slider
constants: {L1: 1.0, L2: 1.0}
variables: {yA: [-2, 2], yB: [-2, 2], xC: [-2, 2]}
equations:
  - yA^2 + xC^2 = L1^2
equations:
  - yB^2 + xC^2 = L2^2
inputs: [yA]
outputs: [yB]
