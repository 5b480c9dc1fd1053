name: hexacrane-unconstrained
description: >
  IRI Hexacrane (Robot 2 of book Fig. 6.6, Sect. 6.4.2, Table 6.1, the row "40 / >6000"): q2 -> q3
  with no pose constraint, the platform free in all six pose coordinates (n = 6), Euclidean cost;
  q2 and q3 are the poses of the sphere task (hexacrane-sphere.yaml), on the sphere (6.19) with
  sigma = 0. Geometry, load, limits and E as hexacrane-sphere.yaml (the anchors there are CHOSEN,
  the book's being lost), and its r = 8, epsilon = 4, delta = 4. GBF solves it; the radius matters
  in 6-D: with r = 6, 10 or 12 (epsilon r/2) GBF did not solve it within 120-300 s.
constants:
  ra: 500          # base anchor radius (chosen)
  h: 550           # base anchor height (chosen)
  rb: 90           # platform anchor radius (chosen)
  zb: -75          # platform anchors along the platform axis (chosen)
  zc: 306          # sphere centre r_c = (0, 0, zc) (book)
  rs: 130          # planning radius r_s (book)
hexapod:
  legs: cable
  units: mm
  base_anchors:                    # azimuths -90, 30, 150 deg, two cables each
    - [0, "-ra", h]
    - [0, "-ra", h]
    - ["ra*cos(pi/6)", "ra*sin(pi/6)", h]
    - ["ra*cos(pi/6)", "ra*sin(pi/6)", h]
    - ["ra*cos(5*pi/6)", "ra*sin(5*pi/6)", h]
    - ["ra*cos(5*pi/6)", "ra*sin(5*pi/6)", h]
  platform_anchors:                # azimuths -150, -30, 90 deg: 60 deg either side of the base point
    - ["rb*cos(-5*pi/6)", "rb*sin(-5*pi/6)", zb]
    - ["rb*cos(-pi/6)", "rb*sin(-pi/6)", zb]
    - ["rb*cos(-pi/6)", "rb*sin(-pi/6)", zb]
    - [0, rb, zb]
    - [0, rb, zb]
    - ["rb*cos(-5*pi/6)", "rb*sin(-5*pi/6)", zb]
  length_limits: [200, 600]
  force_limits: [0.1, 6.58]
  wrench: {center: [0, 0, "-0.6*9.81", 0, 0, 0], shape: 1.0e4, frame: com, com: [0, 0, 0]}
  orientation: tilt_torsion
planning:
  start: {x: "rs*cos(0.55)*sin(0.75)", y: "rs*sin(0.55)*sin(0.75)", z: "zc + rs*cos(0.75)", phi: 0.55, theta: 0.75, sigma: 0}  # q2
  goal: {x: "rs*cos(2.63)*sin(0.75)", y: "rs*sin(2.63)*sin(0.75)", z: "zc + rs*cos(0.75)", phi: 2.63, theta: 0.75, sigma: 0}  # q3
  length_margin: 5
  force_margin: 0.05
  planner: atlas_gbf
  r: 8
  epsilon: 4
  delta: 4
  time_limit: 120
