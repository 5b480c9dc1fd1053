# Three-slider mechanism, unequal connector lengths (book Sect. 2.4, Eq. (2.18)).
name: three-slider-unequal
description: >
  Three-slider mechanism of Sect. 2.4, Eq. (2.18) with L1 = 1 and L2 = 0.8. Input yA, output yB,
  passive xC. The C-space has two smooth components (yA > 0 and yA < 0, since |yA| >= 0.6).
  Expected: eight singular configurations: (+-1, +-0.8, 0), forward and inverse, of type IO, II,
  RPM; (+-0.6, 0, +-0.8), forward only, of type RO, II; no RI and no IIM. The variable ranges
  [-2, 2] were chosen here (the book gives none); they contain the whole C-space.
constants: {L1: 1.0, L2: 0.8}
variables: {yA: [-2, 2], yB: [-2, 2], xC: [-2, 2]}
equations:
  - yA^2 + xC^2 = L1^2
  - yB^2 + xC^2 = L2^2
inputs: [yA]
outputs: [yB]
seed: {yA: 0.8, yB: 0.5292, xC: 0.6}
