# Bad input: a planner parameter value that atlas_gbf rejects, which `check` sets as `plan` does.
# Expected: rejected, exit code 2, one message at line 54, column 23 (1-based): the value.
name: hexacrane-sphere-q1q2
description: >
  IRI Hexacrane (Robot 2 of book Fig. 6.6, Sect. 6.4.2, Table 6.1): q1 = (0.55, pi/2) to q2 = (0.55, 0.75) on the sphere (6.19), n = 2, arc cost (6.20). Geometry, load,
  limits and E as hexacrane-sphere.yaml (the anchors there are CHOSEN, the book's being lost).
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
  pose_parameters: {w1: [0.3, 2.9], w2: [0.0, 1.65]}
  pose_equations:                  # Eq. (6.19)
    - x = rs*cos(w1)*sin(w2)
    - y = rs*sin(w1)*sin(w2)
    - z = zc + rs*cos(w2)
    - phi = w1
    - theta = w2
    - sigma = 0
  start: {w1: 0.55, w2: "pi/2"}    # q1
  goal: {w1: 0.55, w2: 0.75}       # q2
  cost: {sphere_arc: {center: [0, 0, zc], radius: rs}}
  length_margin: 5
  force_margin: 0.05
  planner: atlas_gbf
  r: 8
  epsilon: 4
  delta: 4
  time_limit: 60
  parameters: {alpha: 2}
