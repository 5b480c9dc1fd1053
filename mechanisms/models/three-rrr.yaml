# Planar 3-RRR parallel platform, intermediate joints actuated (book Sect. 3.5.1, Table 3.2 geometry B).
name: three-rrr
description: >
  Planar 3-RRR parallel platform of Sect. 3.5.1 (Fig. 3.6), Table 3.2 geometry B (the complete
  row): ground triangle P1 P2 P3 equilateral of side 2.35, proximal links 1, distal links 1.35,
  platform triangle P7 P8 P9 equilateral of side 1.2. Link L1 is the ground; L_j joins P_{j-1}
  and P_{j+2} and its frame F_j is centred at P_{j-1} with P_{j+2} on its x axis (L2-L4
  proximal, L5-L7 distal, L8 the platform with F8 at P7). Joint J_i sits at P_i. The
  intermediate joints J4, J5, J6 are actuated as in Sect. 3.5.1; the output is the platform pose
  (x7, y7, theta8) = (out.x, out.y, out.theta). Reduced formulation: 11 equations in 14 unknowns
  (c_j, s_j of the 7 moving links, two loop equations); the singularity set is a 2-D surface.
  Value chosen here: P3 = (1.175, 1.175*sqrt(3)) exactly (the book prints 2.035, the rounded
  value). Note: with the intermediate joints actuated each leg acts as a bar P_i-P_{i+6}, and
  because base and platform are similar triangles, at theta8 = 0 the three lines P_i P_{i+6}
  always meet (at the homothety centre): the whole theta8 = 0 slice is forward singular. The
  seed was therefore chosen off that slice: P7 = (0.5, 0.5), theta8 = -0.3, working mode
  (+,+,+), taken to mean every leg triangle P_i P_{i+3} P_{i+6} counter-clockwise.
constants: {side: 2.35, prox: 1.0, dist: 1.35, plat: 1.2}
kind: planar
links: [L1, L2, L3, L4, L5, L6, L7, L8]
joints:
  - {name: J1, type: revolute, between: [L1, L2], at: {L1: [0, 0], L2: [0, 0]}}
  - {name: J2, type: revolute, between: [L1, L3], at: {L1: [side, 0], L3: [0, 0]}}
  - {name: J3, type: revolute, between: [L1, L4], at: {L1: ["side/2", "side/2*sqrt(3)"], L4: [0, 0]}}
  - {name: J4, type: revolute, between: [L2, L5], at: {L2: [prox, 0], L5: [0, 0]}, actuated: true}
  - {name: J5, type: revolute, between: [L3, L6], at: {L3: [prox, 0], L6: [0, 0]}, actuated: true}
  - {name: J6, type: revolute, between: [L4, L7], at: {L4: [prox, 0], L7: [0, 0]}, actuated: true}
  - {name: J7, type: revolute, between: [L5, L8], at: {L5: [dist, 0], L8: [0, 0]}}
  - {name: J8, type: revolute, between: [L6, L8], at: {L6: [dist, 0], L8: [plat, 0]}}
  - {name: J9, type: revolute, between: [L7, L8], at: {L7: [dist, 0], L8: ["plat/2", "plat/2*sqrt(3)"]}}
output: {pose: {link: L8}}
seed: {J1: -1.0155, J2: 1.1522, J3: -3.0399, J4: 2.6064, J5: 2.5948, J6: 2.5643,
       J7: -1.8910, J8: 2.2362, J9: 0.1756, out.x: 0.5, out.y: 0.5, out.theta: -0.3}
