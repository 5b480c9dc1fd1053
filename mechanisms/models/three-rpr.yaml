# Planar 3-RPR parallel platform with actuated, limited prismatic legs (joint form).
name: three-rpr
description: >
  Planar 3-RPR parallel platform (the planar analogue of the Gough-Stewart platform of Sect.
  3.5.2): three legs, each a revolute joint at the base, an actuated prismatic joint along the
  leg and a revolute joint at the platform. The book prints no 3-RPR data; the geometry was
  chosen here: base triangle B1 = (0, 0), B2 = (2, 0), B3 = (1, sqrt(3)) (equilateral, side 2);
  platform triangle (0, 0), (1, 0), (1/2, sqrt(3)/2) in the platform frame (equilateral, side 1,
  frame at platform vertex 1); leg lengths limited to [0.5, 2.0], added as Eq. (4.14) (one
  auxiliary variable and one equation per leg). Each leg consists of a cylinder link `leg_i`
  (frame at B_i, x axis along the leg) and a rod link `rod_i` (frame at the platform joint,
  parallel to the leg frame), so the prismatic coordinate d_i is the leg length |B_i Q_i|.
  Output: the platform pose (out.x, out.y, out.theta). Forward singularities: the three leg
  lines concurrent or parallel; in particular every pose with theta = 0 is forward singular,
  because the two triangles are then homothetic and the leg lines meet at the homothety centre.
  Seed: platform at (0.95, 0), theta = 0.9.
constants: {b: 2.0, p: 1.0, dmin: 0.5, dmax: 2.0}
kind: planar
links: [ground, leg1, rod1, leg2, rod2, leg3, rod3, platform]
joints:
  - {name: A1, type: revolute, between: [ground, leg1], at: {ground: [0, 0], leg1: [0, 0]}}
  - {name: d1, type: prismatic, between: [leg1, rod1], at: {leg1: [0, 0], rod1: [0, 0]}, axis: {leg1: [1, 0]}, actuated: true, limits: [dmin, dmax]}
  - {name: C1, type: revolute, between: [rod1, platform], at: {rod1: [0, 0], platform: [0, 0]}}
  - {name: A2, type: revolute, between: [ground, leg2], at: {ground: [b, 0], leg2: [0, 0]}}
  - {name: d2, type: prismatic, between: [leg2, rod2], at: {leg2: [0, 0], rod2: [0, 0]}, axis: {leg2: [1, 0]}, actuated: true, limits: [dmin, dmax]}
  - {name: C2, type: revolute, between: [rod2, platform], at: {rod2: [0, 0], platform: [p, 0]}}
  - {name: A3, type: revolute, between: [ground, leg3], at: {ground: ["b/2", "b/2*sqrt(3)"], leg3: [0, 0]}}
  - {name: d3, type: prismatic, between: [leg3, rod3], at: {leg3: [0, 0], rod3: [0, 0]}, axis: {leg3: [1, 0]}, actuated: true, limits: [dmin, dmax]}
  - {name: C3, type: revolute, between: [rod3, platform], at: {rod3: [0, 0], platform: ["p/2", "p/2*sqrt(3)"]}}
output: {pose: {link: platform}}
seed: {A1: 0.0, d1: 0.95, C1: 0.9, A2: 2.0712, d2: 0.8928, C2: -1.1712, A3: -2.0508, d3: 0.9042,
       C3: 2.9508, out.x: 0.95, out.y: 0.0, out.theta: 0.9}
