# Planar five-bar linkage (2-RRR), joint form.
name: five-bar
description: >
  Symmetric planar five-bar linkage (two RR legs sharing the end-effector joint P), the standard
  2-DOF parallel mechanism (the book mentions the DexTAR five-bar in ch. 7 but has no five-bar
  case study). It illustrates the forward/inverse singularities of Sects. 2.1-2.2, in joint form
  (Sect. 3.2.1). The book prints no dimensions; these were chosen here: base joints A1 = (0, 0)
  and A2 = (1.5, 0), proximal links A-B of length 1, distal links B-P of length 1.5. Base joints
  A1 and A2 are actuated; the output is the position of P (a point fixed on the left distal
  link, at its far end). Forward singularities: B1, B2 and P aligned; inverse singularities: a
  leg stretched or folded (B1 = 0 or pi, B2 = 0 or pi). Seed: P = (0.6, 1.7) with both elbows
  pointing outwards (B1 = -pi/2, B2 > 0).
constants: {s: 1.5, l1: 1.0, l2: 1.5}
kind: planar
links: [ground, prox1, dist1, prox2, dist2]
joints:
  - {name: A1, type: revolute, between: [ground, prox1], at: {ground: [0, 0], prox1: [0, 0]}, actuated: true}
  - {name: B1, type: revolute, between: [prox1, dist1], at: {prox1: [l1, 0], dist1: [0, 0]}}
  - {name: A2, type: revolute, between: [ground, prox2], at: {ground: [s, 0], prox2: [0, 0]}, actuated: true}
  - {name: B2, type: revolute, between: [prox2, dist2], at: {prox2: [l1, 0], dist2: [0, 0]}}
  - {name: P, type: revolute, between: [dist1, dist2], at: {dist1: [l2, 0], dist2: [l2, 0]}}
output: {point: {link: dist1, at: [l2, 0]}}
seed: {A1: 2.2143, B1: -1.5708, A2: 1.1773, B2: 1.4202, P: 1.9540, out.x: 0.6, out.y: 1.7}
