# Test data: the bundled four-bar (1 DOF) with a planning section; its C-space is a 1-D manifold.
name: four-bar
description: >
  Planar four-bar linkage. It is not one of the book's case studies: it is the simplest closed
  chain to which the definitions of Sects. 2.1-2.2 apply, written in joint form (assembly
  equations of Sect. 3.2.1: (3.1) per revolute joint and (3.23) per moving link). The book
  prints no four-bar dimensions; these were chosen here: ground A-D = 3, crank A-B = 1, coupler
  B-C = 3.5, rocker D-C = 3. Grashof holds (1 + 3.5 <= 3 + 3) and the shortest link is the
  crank, adjacent to the ground, so the crank turns fully and the rocker oscillates. The crank
  joint A is actuated. A one-degree-of-freedom mechanism cannot have a joint-form output (planar
  outputs have dimension 2 or 3), so there is no `output`: only forward singularities are
  defined (Eq. (2.7)). They would be the configurations with coupler and rocker aligned (C = 0
  or C = pi), which this crank-rocker never reaches: its transmission angle stays between 34.8
  and 75.5 degrees, so the forward singularity set is EMPTY (and so is the set G of C-space
  singularities). The C-space has two components, the open and the crossed assembly circuits.
  Seed: crank at A = pi/3, open assembly (joint C above the ground line).
constants: {lAD: 3.0, lAB: 1.0, lBC: 3.5, lDC: 3.0}
kind: planar
links: [ground, crank, coupler, rocker]
joints:
  - {name: A, type: revolute, between: [ground, crank], at: {ground: [0, 0], crank: [0, 0]}, actuated: true}
  - {name: B, type: revolute, between: [crank, coupler], at: {crank: [lAB, 0], coupler: [0, 0]}}
  - {name: C, type: revolute, between: [coupler, rocker], at: {coupler: [lBC, 0], rocker: [lDC, 0]}}
  - {name: D, type: revolute, between: [ground, rocker], at: {ground: [lAD, 0], rocker: [0, 0]}}
seed: {A: 1.0472, B: -0.3964, C: 0.8250, D: 1.4758}
planning:
  start: {A: 1.0472}
  goal: {A: 2.5}
  avoid: none
  r: 0.2
  epsilon: 0.1
