# Bad input: frame com without com in the hexapod section.
# Expected: rejected, exit code 2, one message at line 12, column 11 (1-based).
#   hexapod-com-missing.yaml:12:11
name: hexapod-com-missing
hexapod:
  legs: cable
  units: mm
  base_anchors: [[0, 0, 600], [0, 0, 600], [300, 0, 600], [300, 0, 600], [0, 300, 600], [0, 300, 600]]
  platform_anchors: [[0, 0, 0], [50, 0, 0], [50, 0, 0], [0, 50, 0], [0, 50, 0], [0, 0, 0]]
  length_limits: [200, 600]
  force_limits: [0.1, 6.58]
  wrench: {center: [0, 0, -5.886, 0, 0, 0], shape: 1.0e4, frame: com}
  orientation: tilt_torsion
