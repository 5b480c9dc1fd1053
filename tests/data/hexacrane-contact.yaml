name: hexacrane-contact
description: >
  Test data (not a bundled model): the IRI Hexacrane sphere task of mechanisms/models/hexacrane-sphere.yaml
  with a contact wrench added (Sect. 6.5): w_c = (0, 0, -0.5, 0, 0, 0) N pressing down on the centre of
  mass, with E_c = 1e5 I (a ball of radius 0.00316), in the frame of the weight's ellipsoid (a ball of
  radius 0.01): their Minkowski sum is the ball of radius 0.01316 about w_w + w_c, which the bound
  reproduces exactly. (A lateral contact force of 0.1 N, or a contact ball of radius 0.02, already
  disconnects q2 from q3.)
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
  contact_wrench: {center: [0, 0, -0.5, 0, 0, 0], shape: 1.0e5, frame: com, com: [0, 0, 0]}
  orientation: tilt_torsion
planning:
  pose_parameters: {w1: [0.3, 2.9], w2: [0.0, 1.65]}
  pose_equations:                  # Eq. (6.19): p = r_c + r_s n(w1, w2), phi = w1, theta = w2, sigma = 0
    - x = rs*cos(w1)*sin(w2)
    - y = rs*sin(w1)*sin(w2)
    - z = zc + rs*cos(w2)
    - phi = w1
    - theta = w2
    - sigma = 0
  start: {w1: 0.55, w2: 0.75}      # q2
  goal: {w1: 2.63, w2: 0.75}       # q3
  cost: {sphere_arc: {center: [0, 0, zc], radius: rs}}
  length_margin: 5
  force_margin: 0.05
  planner: atlas_gbf                # A* also solves it, in a few seconds
  r: 8
  epsilon: 4
  delta: 4
  time_limit: 30
