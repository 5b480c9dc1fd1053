name: inria-left-hand
description: >
  The INRIA Left Hand (book ref. [22] of ch. 6, Sect. 6.4.3, Table 6.1): a rigid-leg Gough-Stewart
  platform, forces in (-300, 300) N, a 6-D query without pose constraints. Its geometry, w0 and E
  are lost in the book (given there in SI units, in a frame that translates with the platform).
  CHOSEN here, of the same kind: base anchors in pairs at radius 0.2 m, 12 deg either side of the
  azimuths 0, 120, 240 deg; platform anchors in pairs at radius 0.1 m, 10 deg either side of 60,
  180, 300 deg, 0.03 m below P; leg lengths in (0.45, 0.75) m; a 5 kg load at P, w0 = (0, 0, -49.05,
  0, 0, 0) in the frame at P with the axes of F1 (frame: com), E = diag(0.01, 0.01, 0.01, 1, 1, 1)
  (forces of 10 N and moments of 1 N m about w0). The query: from the home pose (0, 0, 0.55), R = I
  to (0.05, -0.04, 0.6) tilted by 0.2 rad about the axis at azimuth 0.5 rad, torsion 0.15 rad.
  The book's continuation parameters are lost too. CHOSEN: r = 10, epsilon = 5 (in the ambient
  units, where the force variables in N dominate: the path's ambient length is about 41, so about
  four chart radii), delta = 1 for a dense path. A* fills the 6-D region where G + H stays under the
  optimum, some (L/r)^6 charts: with r = 2, epsilon = 1 (this file until 2026-12-24) it ran out of
  memory after 13 604 charts and 361 s, with r = 4, 6, 8 it took 2508, 958 and 471 charts
  (docs/planning.md, Sect. 6).
constants:
  ra: 0.2
  rb: 0.1
  zb: -0.03
  ea: "12*pi/180"
  eb: "10*pi/180"
hexapod:
  legs: rigid
  units: m
  base_anchors:
    - ["ra*cos(-ea)", "ra*sin(-ea)", 0]
    - ["ra*cos(ea)", "ra*sin(ea)", 0]
    - ["ra*cos(2*pi/3 - ea)", "ra*sin(2*pi/3 - ea)", 0]
    - ["ra*cos(2*pi/3 + ea)", "ra*sin(2*pi/3 + ea)", 0]
    - ["ra*cos(4*pi/3 - ea)", "ra*sin(4*pi/3 - ea)", 0]
    - ["ra*cos(4*pi/3 + ea)", "ra*sin(4*pi/3 + ea)", 0]
  platform_anchors:
    - ["rb*cos(-pi/3 + eb)", "rb*sin(-pi/3 + eb)", zb]
    - ["rb*cos(pi/3 - eb)", "rb*sin(pi/3 - eb)", zb]
    - ["rb*cos(pi/3 + eb)", "rb*sin(pi/3 + eb)", zb]
    - ["rb*cos(pi - eb)", "rb*sin(pi - eb)", zb]
    - ["rb*cos(pi + eb)", "rb*sin(pi + eb)", zb]
    - ["rb*cos(-pi/3 - eb)", "rb*sin(-pi/3 - eb)", zb]
  length_limits: [0.45, 0.75]
  force_limits: [-300, 300]
  wrench:
    center: [0, 0, -49.05, 0, 0, 0]
    shape: [[0.01, 0, 0, 0, 0, 0], [0, 0.01, 0, 0, 0, 0], [0, 0, 0.01, 0, 0, 0], [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 1]]
    frame: com
    com: [0, 0, 0]
  orientation: tilt_torsion
planning:
  domain: {x: [-0.3, 0.3], y: [-0.3, 0.3], z: [0.3, 0.8], theta: [-1, 1], sigma: [-1, 1]}
  start: {x: 0, y: 0, z: 0.55, phi: 0.5, theta: 0, sigma: 0}
  goal: {x: 0.05, y: -0.04, z: 0.6, phi: 0.5, theta: 0.2, sigma: 0.15}
  length_margin: 0.003
  force_margin: 3
  planner: atlas_gbf
  r: 10
  epsilon: 5
  delta: 1
  time_limit: 60
