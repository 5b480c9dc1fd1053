# Bad input: a constant named like a pose coordinate (z), which planning equations would not see.
# Expected: rejected, exit code 2, one message at line 6, column 3 (1-based).
#   hexapod-constant-pose-name.yaml:6:3
name: hexapod-constant-pose-name
constants:
  z: 5
hexapod:
  legs: cable
  units: mm
  base_anchors: [[0, 0, 600], [0, 0, 600], [300, 0, 600], [300, 0, 600], [0, 300, 600], [0, 300, 600]]
  platform_anchors: [[0, 0, 0], [50, 0, 0], [50, 0, 0], [0, 50, 0], [0, 50, 0], [0, 0, 0]]
  length_limits: [200, 600]
  force_limits: [0.1, 6.58]
  wrench: {center: [0, 0, -5.886, 0, 0, 0], shape: 1.0e4, frame: com, com: [0, 0, 0]}
  orientation: tilt_torsion
