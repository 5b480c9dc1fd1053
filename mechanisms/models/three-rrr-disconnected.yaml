# A 3-RRR query with no singularity-free path: the atlas closes (book Sect. 5.3.3, Algorithm 5.1 line 35).
name: three-rrr-disconnected
description: >
  The book's constant-orientation query (Sect. 5.4, Example 1) taken literally in working mode
  (+,+,+) (every leg triangle counter-clockwise) on three-rrr-base.yaml: P7 = (0.4, 0.6) to
  P7 = (1.4, 1.5) at theta8 = 0, b_max = 3.333, r = 0.2, epsilon = 0.25. det L_y is negative
  at the start (b = -0.59) and positive at the goal (b = 2.48): the two configurations lie in
  different singularity-free components, so the planner covers the start's component (about 1500
  charts, a small region around the start) and reports that there is no path at this resolution.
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
seed: {J1: -0.7993, J2: 0.9481, J3: 1.9018, J4: 2.5921, J5: 2.3514, J6: 2.9219,
       J7: -1.7928, J8: 2.9837, J9: 1.4594, out.x: 0.4, out.y: 0.6, out.theta: 0.0}
planning:
  start: {out.x: 0.4, out.y: 0.6}
  goal: {out.x: 1.4, out.y: 1.5}
  goal_seed: {J1: 0.2201, J2: 0.3468, J3: -0.9643, J4: 1.0311, J5: 1.7608, J6: 2.3450, J7: -1.2512,
              J8: -2.1077, J9: -1.3808}
  fixed: {out.theta: 0}
  avoid: forward
  b_max: 3.333
  r: 0.2
  epsilon: 0.25
  plot: [out.x, out.y]
