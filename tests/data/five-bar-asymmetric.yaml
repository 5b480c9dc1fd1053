# An asymmetric five-bar (base 2, proximal links 1.2 and 1.0, distal links 1.6 and 1.4). The LP
# relaxations of its RPM system once held elements of 1e-14, below the zero tolerance of CLP's
# factorization: CLP aborted on its own assertion (SingularitiesCli test).
name: five_bar_asym
constants: {s: 2.0, a1: 1.2, b1: 1.6, a2: 1.0, b2: 1.4}
kind: planar
links: [ground, prox1, dist1, prox2, dist2]
joints:
  - {name: A1, type: revolute, between: [ground, prox1], at: {ground: [0, 0], prox1: [0, 0]}, actuated: true}
  - {name: B1, type: revolute, between: [prox1, dist1], at: {prox1: [a1, 0], dist1: [0, 0]}}
  - {name: A2, type: revolute, between: [ground, prox2], at: {ground: [s, 0], prox2: [0, 0]}, actuated: true}
  - {name: B2, type: revolute, between: [prox2, dist2], at: {prox2: [a2, 0], dist2: [0, 0]}}
  - {name: P, type: revolute, between: [dist1, dist2], at: {dist1: [b1, 0], dist2: [b2, 0]}}
output: {point: {link: dist1, at: [b1, 0]}}
seed: {A1: 1.9512, B1: -1.5083, A2: 1.4285, B2: 1.0960, P: 2.0816, out.x: 1.0, out.y: 1.8}
