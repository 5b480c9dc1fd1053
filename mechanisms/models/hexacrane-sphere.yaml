name: hexacrane-sphere
description: >
  IRI Hexacrane, sphere insertion task of book Sect. 6.4.2 (Robot 2 of Fig. 6.6): a cable-driven
  octahedral hexapod hanging a 0.6 kg platform (centre of mass at P, E = 1e4 I), tensions in
  (0.1, 6.58) N, cable lengths in (200, 600) mm; the platform moves on the sphere of radius
  r_s = 130 mm about r_c = (0, 0, 306) mm with its axis along the radius and zero torsion, Eq. (6.19),
  parameterised by (w1, w2). From q2 = (0.55, 0.75) to q3 = (2.63, 0.75) with the arc cost (6.20).
  The book's anchor coordinates are lost (method notes, Appendix A). CHOSEN here, of the same kind
  (octahedral, anchors coincident in pairs): the base anchors at radius 500 mm, height 550 mm, at
  azimuths -90, 30, 150 deg (two cables each); the platform anchors at radius 90 mm, 75 mm below P
  along the platform axis, at azimuths -150, -30, 90 deg, each cable going to the platform point
  60 deg on either side of its base point. With these values q1, q2, q3 are wrench-feasible, the
  straight interpolation q2 -> q3 at w2 = 0.75 is not (w1 in about (1.3, 1.9)), and the three
  queries lie in one component of the wrench-feasible part of the sphere, which a path reaches by
  tilting further (w2 about 1) between the azimuths of q2 and q3. The weight is in the frame of the centre of mass (axes of
  F1): w0 = (0, 0, -0.6*9.81, 0, 0, 0).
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
  planner: atlas_gbf                # A* also solves it, in about half a second
  r: 8
  epsilon: 4
  delta: 4
  time_limit: 30
