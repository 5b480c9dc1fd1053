# Bad input: the platform anchors lie on one line (every leg meets it: J singular at every pose).
# Expected: rejected, exit code 2, one message at line 9, column 21 (1-based).
#   hexapod-collinear-anchors.yaml:9:21
name: hexapod-collinear-anchors
hexapod:
  legs: cable
  units: mm
  base_anchors: [[0, 0, 600], [0, 0, 600], [300, 0, 600], [300, 0, 600], [0, 300, 600], [0, 300, 600]]
  platform_anchors: [[0, 0, 0], [50, 0, 0], [50, 0, 0], [100, 0, 0], [100, 0, 0], [-20, 0, 0]]
  length_limits: [200, 600]
  force_limits: [0.1, 6.58]
  wrench: {center: [0, 0, -5.886, 0, 0, 0], shape: 1.0e4, frame: com, com: [0, 0, 0]}
  orientation: tilt_torsion
