# Bad input: YAML syntax error: the `variables` flow mapping is closed by `}` inside an open [ ].
# Expected: rejected, exit code 2, one message at line 5, column 49 (1-based; yaml-cpp's parser position):
#   malformed.yaml:5:49: YAML syntax error: illegal flow end
name: malformed
variables: {yA: [-2, 2], yB: [-2, 2], xC: [-2, 2}
equations:
  - yA^2 + xC^2 = 1
  - yB^2 + xC^2 = 1
