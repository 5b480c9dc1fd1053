# An asymmetric five-bar whose links (capsules of radius 0.03) must pass a box obstacle blockA
# (0.2 x 0.2 centred at (1, 2.25)) and a ball; from a new-user trial (2026-12-24), where
# OMPL's KPIECE1 on the projected space returned a path through the box as solved.
name: five-bar-obstacle
description: asymmetric five-bar (base 2, links 1.2 / 1.6 and 1.0 / 1.8) among two obstacles
constants: {s: 2.0, l1a: 1.2, l2a: 1.6, l1b: 1.0, l2b: 1.8}
kind: planar
links: [ground, prox1, dist1, prox2, dist2]
joints:
  - {name: A1, type: revolute, between: [ground, prox1], at: {ground: [0, 0], prox1: [0, 0]}, actuated: true}
  - {name: B1, type: revolute, between: [prox1, dist1], at: {prox1: [l1a, 0], dist1: [0, 0]}}
  - {name: A2, type: revolute, between: [ground, prox2], at: {ground: [s, 0], prox2: [0, 0]}, actuated: true}
  - {name: B2, type: revolute, between: [prox2, dist2], at: {prox2: [l1b, 0], dist2: [0, 0]}}
  - {name: P, type: revolute, between: [dist1, dist2], at: {dist1: [l2a, 0], dist2: [l2b, 0]}}
output: {point: {link: dist1, at: [l2a, 0]}}
seed: {A1: 1.95122, B1: -1.50826, A2: 1.0142, B2: 1.5708, P: 2.14203, out.x: 1.0, out.y: 1.8}
geometry:
  prox1: [{shape: capsule, radius: 0.03, length: l1a, pose: {xyz: ["l1a/2", 0, 0], rpy: [0, "pi/2", 0]}}]
  dist1: [{shape: capsule, radius: 0.03, length: l2a, pose: {xyz: ["l2a/2", 0, 0.1], rpy: [0, "pi/2", 0]}}]
  prox2: [{shape: capsule, radius: 0.03, length: l1b, pose: {xyz: ["l1b/2", 0, 0], rpy: [0, "pi/2", 0]}}]
  dist2: [{shape: capsule, radius: 0.03, length: l2b, pose: {xyz: ["l2b/2", 0, 0.2], rpy: [0, "pi/2", 0]}}]
world:
  obstacles:
    - {name: blockA, shape: box, size: [0.2, 0.2, 1.0], pose: {xyz: [1.0, 2.25, 0]}}
    - {name: ball, shape: sphere, radius: 0.1, pose: {xyz: [0.9, 0.5, 0.1]}}
validity: [fcl]
planning:
  start: {out.x: 0.3, out.y: 2.2}
  goal: {out.x: 1.8, out.y: 2.0}
  avoid: forward
  b_max: 5
  r: 0.2
  plot: [out.x, out.y]
