# Gough-Stewart platform in spatial joint form: 6 UPS legs (book Sects. 3.5.2 and 4.5.2, Table 4.2 geometry).
name: gough-stewart-joints
description: >
  Gough-Stewart platform written with joints (Sect. 3.2.1): 14 links (ground, six lower legs
  `low_i`, six upper legs `up_i`, platform) and, per leg, a universal joint U_i at the base, an
  actuated prismatic joint d_i along the leg and a spherical joint S_i at the platform; mobility
  6, output the platform pose (out.x, out.y, out.z, out.phi, out.theta, out.sigma). Geometry:
  Table 4.2 (Gosselin [6], used in Sect. 4.5.2), in mm: base anchors at radius 136.0, platform
  anchors at radius 78.92. Values chosen here, because they are lost: the x and y signs and leg
  1, taken from the 3-fold symmetric reconstruction of method.md 3.7.2 (all six legs then have
  the same horizontal offset 68.0 in the home pose); the z components, taken positive as printed
  (base anchors at z = +23.10 in F1, platform anchors at z = +37.10 in the platform frame); the
  universal-joint axes: first axis fixed in the ground, horizontal and tangent to the base
  circle at the anchor, (-y_i, x_i, 0); second axis the local z axis of the lower leg. Each
  lower and upper leg frame has its x axis along the leg, the lower one at the U centre and the
  upper one at the S centre, so d_i is the leg length. Leg-length limits [454.5, 504.5] as in
  Sect. 4.5.2 (added as Eq. (4.14)). Seed: the home pose, R = I (phi = theta = sigma = 0; note
  that phi is undetermined at theta = 0, where the azimuth-tilt-torsion angles are singular),
  platform frame at (0, 0, 460), all legs 478.855 long.
constants: {dmin: 454.5, dmax: 504.5}
kind: spatial
links: [ground, low1, up1, low2, up2, low3, up3, low4, up4, low5, up5, low6, up6, platform]
joints:
  # leg 1
  - {name: U1, type: universal, between: [ground, low1], at: {ground: [-92.58, 99.64, 23.10], low1: [0, 0, 0]},
     axis: {ground: [-99.64, -92.58, 0], low1: [0, 0, 1]}}
  - {name: d1, type: prismatic, between: [low1, up1], at: {low1: [0, 0, 0], up1: [0, 0, 0]}, axis: {low1: [1, 0, 0]},
     actuated: true, limits: [dmin, dmax]}
  - {name: S1, type: spherical, between: [up1, platform], at: {up1: [0, 0, 0], platform: [-30.00, 73.00, 37.10]}}
  # leg 2
  - {name: U2, type: universal, between: [ground, low2], at: {ground: [-132.58, 30.36, 23.10], low2: [0, 0, 0]},
     axis: {ground: [-30.36, -132.58, 0], low2: [0, 0, 1]}}
  - {name: d2, type: prismatic, between: [low2, up2], at: {low2: [0, 0, 0], up2: [0, 0, 0]}, axis: {low2: [1, 0, 0]},
     actuated: true, limits: [dmin, dmax]}
  - {name: S2, type: spherical, between: [up2, platform], at: {up2: [0, 0, 0], platform: [-78.22, -10.52, 37.10]}}
  # leg 3
  - {name: U3, type: universal, between: [ground, low3], at: {ground: [-40.00, -130.00, 23.10], low3: [0, 0, 0]},
     axis: {ground: [130.00, -40.00, 0], low3: [0, 0, 1]}}
  - {name: d3, type: prismatic, between: [low3, up3], at: {low3: [0, 0, 0], up3: [0, 0, 0]}, axis: {low3: [1, 0, 0]},
     actuated: true, limits: [dmin, dmax]}
  - {name: S3, type: spherical, between: [up3, platform], at: {up3: [0, 0, 0], platform: [-48.22, -62.48, 37.10]}}
  # leg 4
  - {name: U4, type: universal, between: [ground, low4], at: {ground: [40.00, -130.00, 23.10], low4: [0, 0, 0]},
     axis: {ground: [130.00, 40.00, 0], low4: [0, 0, 1]}}
  - {name: d4, type: prismatic, between: [low4, up4], at: {low4: [0, 0, 0], up4: [0, 0, 0]}, axis: {low4: [1, 0, 0]},
     actuated: true, limits: [dmin, dmax]}
  - {name: S4, type: spherical, between: [up4, platform], at: {up4: [0, 0, 0], platform: [48.22, -62.48, 37.10]}}
  # leg 5
  - {name: U5, type: universal, between: [ground, low5], at: {ground: [132.58, 30.36, 23.10], low5: [0, 0, 0]},
     axis: {ground: [-30.36, 132.58, 0], low5: [0, 0, 1]}}
  - {name: d5, type: prismatic, between: [low5, up5], at: {low5: [0, 0, 0], up5: [0, 0, 0]}, axis: {low5: [1, 0, 0]},
     actuated: true, limits: [dmin, dmax]}
  - {name: S5, type: spherical, between: [up5, platform], at: {up5: [0, 0, 0], platform: [78.22, -10.52, 37.10]}}
  # leg 6
  - {name: U6, type: universal, between: [ground, low6], at: {ground: [92.58, 99.64, 23.10], low6: [0, 0, 0]},
     axis: {ground: [-99.64, 92.58, 0], low6: [0, 0, 1]}}
  - {name: d6, type: prismatic, between: [low6, up6], at: {low6: [0, 0, 0], up6: [0, 0, 0]}, axis: {low6: [1, 0, 0]},
     actuated: true, limits: [dmin, dmax]}
  - {name: S6, type: spherical, between: [up6, platform], at: {up6: [0, 0, 0], platform: [30.00, 73.00, 37.10]}}
output: {pose: {link: platform}}
seed: {d1: 478.8548, d2: 478.8551, d3: 478.8554, d4: 478.8554, d5: 478.8551, d6: 478.8548,
       out.x: 0.0, out.y: 0.0, out.z: 460.0, out.phi: 0.0, out.theta: 0.0, out.sigma: 0.0}
