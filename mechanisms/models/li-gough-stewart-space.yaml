name: li-gough-stewart-space
description: >
  Gough-Stewart platform of Li et al. (book ref. [21] of ch. 6, Sect. 6.4.3, Table 6.1), rigid
  legs, forces in (-300, 300) N, w0 = (0, 0, 1, 0, 0, 0) (a unit force along z at P, axes of F1),
  E = I. Query 2: only the orientation fixed (6.14), n = 3, from p_s = (0.4, 0, 0.1) to p_g =
  (0.3, 0, 0.1). Geometry: the anchors of Table 3.3 (Li et al.) with the signs and leg 1 chosen
  as in gough-stewart.yaml, read in m (the query's units: the book prints p_s in m). CHOSEN here,
  being lost: the leg lengths in (0.05, 0.8) m and the fixed orientation R = I (phi = theta =
  sigma = 0). NOT reproduced: in the book the straight path p_s -> p_g crosses det J = 0 and the
  planned one goes around; with these choices the segment is wrench-feasible (a scan of fixed
  orientations found the singularity curve of the (x, y) slice always running from one length
  limit to another, so that where it cuts the segment p_s and p_g lie on opposite sides and no
  wrench-feasible path joins them).
hexapod:
  legs: rigid
  units: m
  base_anchors:                    # Table 3.3, mm / 1000
    - [-0.09258, 0.09964, 0.02310]
    - [-0.13258, 0.03036, 0.02845]
    - [-0.04000, -0.12000, 0.03118]
    - [0.04600, -0.13000, 0.00310]
    - [0.13000, 0.02336, 0.01348]
    - [0.08258, 0.08977, 0.00876]
  platform_anchors:
    - [-0.03000, 0.07300, 0.03710]
    - [-0.07822, -0.01052, 0.02300]
    - [-0.04822, -0.06248, 0.03360]
    - [0.04422, -0.05648, 0.02550]
    - [0.07022, -0.02052, 0.03410]
    - [0.03400, 0.04500, 0.03900]
  length_limits: [0.05, 0.8]
  force_limits: [-300, 300]
  wrench: {center: [0, 0, 1, 0, 0, 0], shape: 1, frame: com, com: [0, 0, 0]}
  orientation: tilt_torsion
planning:
  fixed: {phi: 0, theta: 0, sigma: 0}
  domain: {x: [-0.6, 0.6], y: [-0.6, 0.6], z: [0.02, 0.6], phi: [-1, 1]}
  start: {x: 0.4, y: 0, z: 0.1}
  goal: {x: 0.3, y: 0, z: 0.1}
  length_margin: 0.005
  force_margin: 3
  planner: atlas_gbf
  r: 2
  epsilon: 1
  delta: 1
  time_limit: 60
