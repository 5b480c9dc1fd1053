# Bad input: the six base anchors are one point (every leg passes through it).
# Expected: rejected, exit code 2, one message at line 8, column 17 (1-based).
#   hexapod-coincident-anchors.yaml:8:17
name: hexapod-coincident-anchors
hexapod:
  legs: rigid
  units: mm
  base_anchors: [[0, 0, 600], [0, 0, 600], [0, 0, 600], [0, 0, 600], [0, 0, 600], [0, 0, 600]]
  platform_anchors: [[0, 0, 0], [50, 0, 0], [50, 0, 0], [0, 50, 0], [0, 50, 0], [0, 0, 0]]
  length_limits: [200, 600]
  force_limits: [-100, 100]
  wrench: {center: [0, 0, -5.886, 0, 0, 0], shape: 1.0e4, frame: com, com: [0, 0, 0]}
  orientation: tilt_torsion
