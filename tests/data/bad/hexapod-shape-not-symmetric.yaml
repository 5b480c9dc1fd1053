# Bad input: a wrench shape that is not symmetric in the hexapod section.
# Expected: rejected, exit code 2, one message at line 12, column 52 (1-based).
#   hexapod-shape-not-symmetric.yaml:12:52
name: hexapod-shape-not-symmetric
hexapod:
  legs: cable
  units: mm
  base_anchors: [[0, 0, 600], [0, 0, 600], [300, 0, 600], [300, 0, 600], [0, 300, 600], [0, 300, 600]]
  platform_anchors: [[0, 0, 0], [50, 0, 0], [50, 0, 0], [0, 50, 0], [0, 50, 0], [0, 0, 0]]
  length_limits: [200, 600]
  force_limits: [0.1, 6.58]
  wrench: {center: [0, 0, -5.886, 0, 0, 0], shape: [[1, 2, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0], [0, 0, 1, 0, 0, 0], [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 1]], frame: com, com: [0, 0, 0]}
  orientation: tilt_torsion
