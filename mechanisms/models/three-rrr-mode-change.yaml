# A 3-RRR path on which the platform rotates and two legs change working mode (book Sect. 5.4, Example 2, Fig. 5.13).
name: three-rrr-mode-change
description: >
  The 3-RRR of three-rrr-base.yaml on its whole 3-D singularity-free manifold (x7, y7, theta8
  free): from P7 = (0.4, 0.6), theta8 = 0 in working mode (+,+,-) (the start of
  three-rrr-plan.yaml) to P7 = (0.4, 0.6), theta8 = 0.6 in mode (-,-,-). The book's start and
  goal are lost; this query was chosen so that, as in Fig. 5.13, the platform rotates and two
  legs change working mode (legs 1 and 2; the path crosses inverse singularities, where a leg is
  stretched or folded, but never a forward one). b_max = 3.333, r = 0.3 and epsilon = 0.25 as in
  the book.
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
  start: {out.x: 0.4, out.y: 0.6, out.theta: 0}
  goal: {out.x: 0.4, out.y: 0.6, out.theta: 0.6}
  goal_seed: {J1: 2.7649, J2: -3.0696, J3: -1.2940, J4: -2.5921, J5: -1.6708, J6: -2.4130, J7: 0.4272,
              J8: -0.9428, J9: -1.9762}
  avoid: forward
  b_max: 3.333
  r: 0.3
  epsilon: 0.25
  time_limit: 30
  plot: [out.x, out.y]
