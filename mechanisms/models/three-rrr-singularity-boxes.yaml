# The 3-RRR query of three-rrr-plan.yaml planned on C itself with its forward singularity set as an
# obstacle (issue 7).
name: three-rrr-singularity-boxes
description: >
  three-rrr-plan.yaml (Sect. 5.4, Example 1: constant orientation theta8 = 0, working mode
  (+,+,-)) with 'avoid: none': OMPL's RRTConnect plans on the C-space slice itself (a
  ProjectedStateSpace of Phi and out.theta = 0), and the validity checker 'singularity_boxes'
  makes every state inside a box of the slice's forward singularity set, inflated by 0.001 (the
  boxes are flat in the fixed coordinates L8.c, L8.s: the margin catches states that Newton puts
  within rounding of them), invalid. The set is read
  from three-rrr-plan-forward.boxes.json, saved by
    singularis singularities three-rrr-plan.yaml --set forward --sigma 0.25 --fix out.theta=0
      --out three-rrr-plan-forward.boxes.json
  (complete: 2209 boxes, 13727 processed, 675 s; too long to repeat on demand). The boxes
  enclose every forward singularity of the slice, so a path whose states all lie outside them,
  finely enough, keeps the sign of det L_y. 'delta: 0.01' makes the constrained space check
  motions that finely (OMPL validates states along each motion, not the motion itself: at the
  default 0.05 a motion can cut a corner of a box between two checked states).
constants: {side: 2.35, prox: 1.0, dist: 1.35, plat: 1.2}
kind: planar
links: [L1, L2, L3, L4, L5, L6, L7, L8]
joints:
  - {name: J1, type: revolute, between: [L1, L2], at: {L1: [0, 0], L2: [0, 0]}, actuated: true}
  - {name: J2, type: revolute, between: [L1, L3], at: {L1: [side, 0], L3: [0, 0]}, actuated: true}
  - {name: J3, type: revolute, between: [L1, L4], at: {L1: ["side/2", "side/2*sqrt(3)"], L4: [0, 0]}, actuated: true}
  - {name: J4, type: revolute, between: [L2, L5], at: {L2: [prox, 0], L5: [0, 0]}}
  - {name: J5, type: revolute, between: [L3, L6], at: {L3: [prox, 0], L6: [0, 0]}}
  - {name: J6, type: revolute, between: [L4, L7], at: {L4: [prox, 0], L7: [0, 0]}}
  - {name: J7, type: revolute, between: [L5, L8], at: {L5: [dist, 0], L8: [0, 0]}}
  - {name: J8, type: revolute, between: [L6, L8], at: {L6: [dist, 0], L8: [plat, 0]}}
  - {name: J9, type: revolute, between: [L7, L8], at: {L7: [dist, 0], L8: ["plat/2", "plat/2*sqrt(3)"]}}
output: {pose: {link: L8}}
seed: {J1: -0.7993, J2: 0.9481, J3: 0.4074, J4: 2.5921, J5: 2.3514, J6: -2.9219,
       J7: -1.7928, J8: 2.9837, J9: 2.5145, out.x: 0.4, out.y: 0.6, out.theta: 0.0}
validity: [{singularity_boxes: {file: three-rrr-plan-forward.boxes.json, margin: 0.001}}]
planning:
  start: {out.x: 0.4, out.y: 0.6}
  goal: {out.x: 1.4, out.y: 1.5}
  goal_seed: {J1: 0.2201, J2: 0.3468, J3: 2.0612, J4: 1.0311, J5: 1.7608, J6: -2.3450, J7: -1.2512,
              J8: -2.1077, J9: 0.2839}
  fixed: {out.theta: 0}
  avoid: none
  planner: RRTConnect
  delta: 0.01
  plot: [out.x, out.y]
