# Bad input: six force limits for a cable robot, the fourth of them negative.
# Expected: rejected, exit code 2, one message at the fourth pair, line 11, column 57 (1-based).
#   hexapod-one-leg-pushing.yaml:11:57
name: hexapod-one-leg-pushing
hexapod:
  legs: cable
  units: mm
  base_anchors: [[0, 0, 600], [0, 0, 600], [300, 0, 600], [300, 0, 600], [0, 300, 600], [0, 300, 600]]
  platform_anchors: [[0, 0, 0], [50, 0, 0], [50, 0, 0], [0, 50, 0], [0, 50, 0], [0, 0, 0]]
  length_limits: [200, 600]
  force_limits: [[0.1, 6.58], [0.1, 6.58], [0.1, 6.58], [-1, 6.58], [0.1, 6.58], [0.1, 6.58]]
  wrench: {center: [0, 0, -5.886, 0, 0, 0], shape: 1.0e4, frame: com, com: [0, 0, 0]}
  orientation: tilt_torsion
