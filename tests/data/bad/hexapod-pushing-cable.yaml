# Bad input: a cable with a negative force limit in the hexapod section.
# Expected: rejected, exit code 2, one message at line 11, column 17 (1-based).
#   hexapod-pushing-cable.yaml:11:17
name: hexapod-pushing-cable
hexapod:
  legs: cable
  units: mm
  base_anchors: [[0, 0, 600], [0, 0, 600], [300, 0, 600], [300, 0, 600], [0, 300, 600], [0, 300, 600]]
  platform_anchors: [[0, 0, 0], [50, 0, 0], [50, 0, 0], [0, 50, 0], [0, 50, 0], [0, 0, 0]]
  length_limits: [200, 600]
  force_limits: [-1, 6.58]
  wrench: {center: [0, 0, -5.886, 0, 0, 0], shape: 1.0e4, frame: com, com: [0, 0, 0]}
  orientation: tilt_torsion
