# Bad input: a double-quoted equation with an escape (\t) and an unknown symbol `bar`. Its text is
# not the one on the line, so the error points at the start of the scalar (its quote), and the
# message shows the tab as a space. Expected: rejected, exit code 2, one message at line 9, column 5:
#   escaped-expression.yaml:9:5: in equation 2 'x^2 + y^2 = 1 +   bar': unknown symbol 'bar'
name: escaped-expression
variables: {x: [-2, 2], y: [-2, 2]}
equations:
  - x^2 - y = 0
  - "x^2 + y^2 = 1 + \t bar"
inputs: [x]
