# Singularity-free planning of the planar 3-RRR at constant orientation (book Sect. 5.4, Example 1).
name: three-rrr-plan
description: >
  The 3-RRR of three-rrr-base.yaml (base joints actuated, Table 3.2 geometry B) on the
  constant-orientation slice theta8 = 0 (out.theta is fixed, so the manifold is 2-D), from
  P7 = (0.4, 0.6) to P7 = (1.4, 1.5) as in the book, with b_max = 3.333, r = 0.2 and epsilon =
  0.25. Adjusted working mode: in (+,+,+) (every leg triangle counter-clockwise, the seed of
  three-rrr-base.yaml) det L_y is negative at the start and positive at the goal, so the two lie
  in different singularity-free components and no path exists (three-rrr-disconnected.yaml).
  Leg 3 of that start is nearly folded (J6 = 2.92), and with its elbow flipped, mode (+,+,-),
  both configurations share one component: this file plans in (+,+,-). The path stays in that
  working mode (Fig. 5.9). Seed: the start; goal_seed: the (+,+,-) inverse kinematics of the
  goal (Newton's continuation from the start would pull P9 within 0.35 of its base, out of reach
  of leg 3).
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
planning:
  start: {out.x: 0.4, out.y: 0.6}
  goal: {out.x: 1.4, out.y: 1.5}
  goal_seed: {J1: 0.2201, J2: 0.3468, J3: 2.0612, J4: 1.0311, J5: 1.7608, J6: -2.3450, J7: -1.2512,
              J8: -2.1077, J9: 0.2839}
  fixed: {out.theta: 0}
  avoid: forward
  b_max: 3.333
  r: 0.2
  epsilon: 0.25
  plot: [out.x, out.y]
