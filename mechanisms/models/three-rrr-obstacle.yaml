# The 3-RRR planning problem of three-rrr-plan.yaml with solids and an obstacle (collision-aware planning).
name: three-rrr-obstacle
description: >
  three-rrr-plan.yaml (Sect. 5.4, Example 1: constant orientation, working mode (+,+,-), forward
  singularities avoided with b_max = 3.333) with link geometry -- legs as capsules of radius 0.03
  along their joint-to-joint segments, the platform as a thin disc inside its triangle, stacked
  in layers as real planar parallel robots are (the singularity-free path of three-rrr-plan.yaml
  sweeps legs 1 and 3 across each other and under the platform) -- and a post (radius 0.08 at
  (1.298, 2.348), through every layer) that leg 3's distal link sweeps over when the mechanism
  moves along the straight start-goal segment of C (projected onto the slice; the straight
  motion of P7 itself is out of reach of leg 3). Validity: the domain and FCL collisions.
constants: {side: 2.35, prox: 1.0, dist: 1.35, plat: 1.2, thick: 0.03}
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
geometry:                          # layers: proximal links z = 0, distal links 0.1, 0.2, 0.3, platform 0.4
  L2: [{shape: capsule, radius: thick, length: prox, pose: {xyz: ["prox/2", 0], rpy: [0, "pi/2", 0]}}]
  L3: [{shape: capsule, radius: thick, length: prox, pose: {xyz: ["prox/2", 0], rpy: [0, "pi/2", 0]}}]
  L4: [{shape: capsule, radius: thick, length: prox, pose: {xyz: ["prox/2", 0], rpy: [0, "pi/2", 0]}}]
  L5: [{shape: capsule, radius: thick, length: dist, pose: {xyz: ["dist/2", 0, 0.1], rpy: [0, "pi/2", 0]}}]
  L6: [{shape: capsule, radius: thick, length: dist, pose: {xyz: ["dist/2", 0, 0.2], rpy: [0, "pi/2", 0]}}]
  L7: [{shape: capsule, radius: thick, length: dist, pose: {xyz: ["dist/2", 0, 0.3], rpy: [0, "pi/2", 0]}}]
  L8: [{shape: cylinder, radius: 0.3, length: 0.05, pose: {xyz: ["plat/2", "plat/(2*sqrt(3))", 0.4]}}]
world:
  obstacles:
    - {name: post, shape: cylinder, radius: 0.08, length: 1.0, pose: {xyz: [1.298, 2.348, 0]}}
validity: [fcl]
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
