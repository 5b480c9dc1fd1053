name: hexacrane-torsion
description: >
  Test data (not a bundled model): the IRI Hexacrane of mechanisms/models/hexacrane-sphere.yaml turning
  about its vertical axis and moving up and down at x = y = 0, phi = theta = 0 (R = Rz(sigma)), from
  (z, sigma) = (445, 3.0) to (445, -3.0). Near z = 445 only torsions near +-pi are wrench-feasible in that
  region (the cable lengths leave their limits towards sigma = 0, where det J also vanishes on the way):
  the two queries are joined only across sigma = pi.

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
  fixed: {x: 0, y: 0, phi: 0, theta: 0}
  start: {z: 445, sigma: 3.0}
  goal: {z: 445, sigma: -3.0}
  length_margin: 5
  force_margin: 0.05
  planner: atlas_astar
  r: 8
  epsilon: 4
  delta: 4
  time_limit: 30
