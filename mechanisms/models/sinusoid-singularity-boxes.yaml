# The sinusoid query of sinusoid-plan.yaml planned on C itself with its forward singularity set as an
# obstacle (issue 7).
name: sinusoid-singularity-boxes
description: >
  sinusoid-plan.yaml (Sect. 5.4) with 'avoid: none': OMPL's RRTConnect plans on the C-space
  itself (a ProjectedStateSpace of Phi), whose shortest paths cross the singular rings, and the
  validity checker 'singularity_boxes' makes every state inside the boxes of the forward
  singularity set, inflated by a margin of 0.05, invalid. The set is computed on demand by
  branch-and-prune (sigma 0.1, about a second). Its boxes are thin across the rings (q1 within
  about 1e-11 of -0.5), so without the margin a path could step over them between two states; with it, and
  since the set is a complete enclosure, a path outside the boxes keeps the sign of det L_y.
constants: {alpha: 0.5, beta: 0.25}
variables: {q1: [-1, 1], q2: [-5, 5], q3: [-5, 5]}
equations:
  - q1 - alpha*cos(beta*(q2^2 + q3^2)) = 0
inputs: [q1, q2]
seed: {q1: -0.0001, q2: -4.325, q3: -0.378}
validity: [{singularity_boxes: {sigma: 0.1, set: forward, margin: 0.05}}]
planning:
  start: {q2: -4.325, q3: -0.378}
  goal: {q2: 4.325, q3: -0.378}
  avoid: none
  planner: RRTConnect
  plot: [q2, q3]
