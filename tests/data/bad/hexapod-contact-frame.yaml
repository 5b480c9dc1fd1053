# Bad input: a contact wrench in another frame than the load's wrench (Sect. 6.5).
# Expected: rejected, exit code 2, one message at line 13, column 72 (1-based).
#   hexapod-contact-frame.yaml:13:72
name: hexapod-contact-frame
hexapod:
  legs: cable
  units: mm
  base_anchors: [[0, 0, 600], [0, 0, 600], [300, 0, 600], [300, 0, 600], [0, 300, 600], [0, 300, 600]]
  platform_anchors: [[0, 0, 0], [50, 0, 0], [50, 0, 0], [0, 50, 0], [0, 50, 0], [0, 0, 0]]
  length_limits: [200, 600]
  force_limits: [0.1, 6.58]
  wrench: {center: [0, 0, -5.886, 0, 0, 0], shape: 1.0e4, frame: com, com: [0, 0, 0]}
  contact_wrench: {center: [0, 0, -0.5, 0, 0, 0], shape: 1.0e4, frame: platform}
  orientation: tilt_torsion
