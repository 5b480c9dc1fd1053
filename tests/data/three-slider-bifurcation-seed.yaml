# The bundled three-slider with its seed where the two ellipses of C cross. Expected: mobility 1
# (taken at assemblies near the seed), not "mobility 2 ... under-actuated".
name: three-slider-bifurcation-seed
description: >
  Three-slider mechanism of Sect. 2.4 (Fig. 2.6), Eq. (2.18) with L1 = L2 = 1. Sliders A and B
  run along the Y axis, slider C along the X axis; connector A-C has length L1 and B-C has
  length L2 (the equations, not the prose, are authoritative). Input yA, output yB, passive xC.
  The C-space is two ellipses (yB = +-yA) crossing at (0, 0, +-1). Expected: six singular
  configurations, all both forward and inverse: (+-1, +-1, 0) of type IO, II, RPM and (0, 0,
  +-1) of type RI, RO, IIM. The variable ranges [-2, 2] were chosen here (the book gives none);
  they contain the whole C-space.
constants: {L1: 1.0, L2: 1.0}
variables: {yA: [-2, 2], yB: [-2, 2], xC: [-2, 2]}
equations:
  - yA^2 + xC^2 = L1^2
  - yB^2 + xC^2 = L2^2
inputs: [yA]
outputs: [yB]
seed: {yA: 0, yB: 0, xC: 1}  # where the two ellipses of C cross: rank Phi_q is 1 here, 2 elsewhere on C
