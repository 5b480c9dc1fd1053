# Bad input (mobility): the five-bar has mobility 2 (3 x 4 moving links - 2 x 5 revolute joints),
# but only one joint (A1) is actuated and there is no output. Expected: rejected, exit code 2, with
# a mobility message such as
#   five-bar-underactuated.yaml:12:3: mobility is 2 but 1 joint is actuated
# (12:3 is the mark of the `joints` sequence; the `joints` key itself is at 11:1).
name: five-bar-underactuated
description: The five-bar of mechanisms/models/five-bar.yaml with A2 not actuated and no output.
constants: {s: 1.5, l1: 1.0, l2: 1.5}
kind: planar
links: [ground, prox1, dist1, prox2, dist2]
joints:
  - {name: A1, type: revolute, between: [ground, prox1], at: {ground: [0, 0], prox1: [0, 0]}, actuated: true}
  - {name: B1, type: revolute, between: [prox1, dist1], at: {prox1: [l1, 0], dist1: [0, 0]}}
  - {name: A2, type: revolute, between: [ground, prox2], at: {ground: [s, 0], prox2: [0, 0]}}
  - {name: B2, type: revolute, between: [prox2, dist2], at: {prox2: [l1, 0], dist2: [0, 0]}}
  - {name: P, type: revolute, between: [dist1, dist2], at: {dist1: [l2, 0], dist2: [l2, 0]}}
seed: {A1: 2.2143, B1: -1.5708, A2: 1.1773, B2: 1.4202, P: 1.9540}
