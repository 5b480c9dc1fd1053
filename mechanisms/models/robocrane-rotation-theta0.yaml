name: robocrane-rotation-theta0
description: >
  Robot 1 of book Fig. 6.6 (Sect. 6.4.1, Table 6.1): a cable-driven octahedral hexapod inspired by
  the NIST RoboCrane, the platform hanging under gravity, E = 1e4 I. Rotation-only slice: x, y, z
  and sigma fixed (6.14), n = 2, from q_s' = (0.5, 0), on the line theta = 0 to q_g = (1.95, 0.45) with the SO(3)
  geodesic cost. The book's anchors, weight and length limits are lost (method notes, Sect. 5.6).
  CHOSEN here, of the same kind (octahedral, anchors coincident in pairs): base anchors at radius
  400 mm, height 600 mm, azimuths -90, 30, 150 deg (two cables each); platform anchors at radius
  120 mm in the plane of P, azimuths -150, -30, 90 deg, each cable going to the platform point 60
  deg on either side of its base point; a 0.1 kg load with its centre of mass 50 mm below P, w0 =
  (0, 0, -0.981, 0, 0, 0) N in the frame of the centre of mass; lengths in (200, 800) mm; the
  book's tension envelope (0.05, 0.5) N taken as the force limits. The slice is the one at P =
  (60, 100, 250) mm (near the book's fragments "x = 60", y in [150, 250]; at y = 150 theta = 0 is
  not feasible): its wrench-feasible set is
  a band about theta = 0 (one orientation, Rz(0), feasible for every phi) with lobes towards
  theta = +-0.6. The paths stay on theta >= 0: from a start off the line theta = 0 the atlas does
  not cross it (no_path for (1, -0.1) -> (1, 0.1) although both halves solve; along theta = 0 only
  phi changes, a neck of ambient width pi below the chart radius r = 8; with r = 1 it solves,
  docs/planning.md section 6).
constants:
  ra: 400          # base anchor radius (chosen)
  h: 600           # base anchor height (chosen)
  rb: 120          # platform anchor radius (chosen)
  zb: 0            # platform anchors in the plane of P (chosen)
hexapod:
  legs: cable
  units: mm
  base_anchors:
    - [0, "-ra", h]
    - [0, "-ra", h]
    - ["ra*cos(pi/6)", "ra*sin(pi/6)", h]
    - ["ra*cos(pi/6)", "ra*sin(pi/6)", h]
    - ["ra*cos(5*pi/6)", "ra*sin(5*pi/6)", h]
    - ["ra*cos(5*pi/6)", "ra*sin(5*pi/6)", h]
  platform_anchors:
    - ["rb*cos(-5*pi/6)", "rb*sin(-5*pi/6)", zb]
    - ["rb*cos(-pi/6)", "rb*sin(-pi/6)", zb]
    - ["rb*cos(-pi/6)", "rb*sin(-pi/6)", zb]
    - [0, rb, zb]
    - [0, rb, zb]
    - ["rb*cos(-5*pi/6)", "rb*sin(-5*pi/6)", zb]
  length_limits: [200, 800]
  force_limits: [0.05, 0.5]
  wrench: {center: [0, 0, "-0.1*9.81", 0, 0, 0], shape: 1.0e4, frame: com, com: [0, 0, -50]}
  orientation: tilt_torsion
planning:
  fixed: {x: 60, y: 100, z: 250, sigma: 0}
  start: {phi: 0.5, theta: 0}
  goal: {phi: 1.95, theta: 0.45}
  cost: so3_geodesic
  length_margin: 5
  force_margin: 0.005
  planner: atlas_astar
  r: 8
  epsilon: 4
  delta: 4
  time_limit: 60
