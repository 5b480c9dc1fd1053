# Bad input: six length limits, the second of them starting at 0.
# Expected: rejected, exit code 2, one message at the second pair, line 10, column 31 (1-based).
#   hexapod-one-leg-length-zero.yaml:10:31
name: hexapod-one-leg-length-zero
hexapod:
  legs: cable
  units: mm
  base_anchors: [[0, 0, 600], [0, 0, 600], [300, 0, 600], [300, 0, 600], [0, 300, 600], [0, 300, 600]]
  platform_anchors: [[0, 0, 0], [50, 0, 0], [50, 0, 0], [0, 50, 0], [0, 50, 0], [0, 0, 0]]
  length_limits: [[200, 600], [0, 600], [200, 600], [200, 600], [200, 600], [200, 600]]
  force_limits: [0.1, 6.58]
  wrench: {center: [0, 0, -5.886, 0, 0, 0], shape: 1.0e4, frame: com, com: [0, 0, 0]}
  orientation: tilt_torsion
