# Planar 3-RRR parallel platform, base joints actuated (book Sect. 5.4 prototype, Table 3.2 geometry B).
name: three-rrr-base
description: >
  Planar 3-RRR parallel platform with the BASE joints J1, J2, J3 actuated: the IRI prototype of
  Sect. 5.4 (Fig. 5.7), whose text speaks of legs flipping when "actuating the A_i joints"
  (method.md 4.4 reads this as base actuation, an interpretation). Same formulation as Sect.
  3.5.1 and Table 3.2 geometry B: ground triangle P1 P2 P3 equilateral of side 2.35, proximal
  links 1, distal links 1.35, platform equilateral of side 1.2; L1 is the ground, L_j joins
  P_{j-1} and P_{j+2} with frame F_j centred at P_{j-1}, L8 is the platform with F8 at P7.
  Output: platform pose (x7, y7, theta8) = (out.x, out.y, out.theta). Up to 8 working modes
  (sign triples of the leg triangles P_i P_{i+3} P_{i+6}). Reduced formulation: 11 equations in
  14 unknowns. Value chosen here: P3 = (1.175, 1.175*sqrt(3)) exactly (printed 2.035). Seed: the
  start pose of Example 1 of Sect. 5.4, P7 = (0.4, 0.6), theta8 = 0, working mode (+,+,+), taken
  to mean every leg triangle counter-clockwise.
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
