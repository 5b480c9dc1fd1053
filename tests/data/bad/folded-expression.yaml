# Bad input: a folded (multi-line) equation with an unknown symbol `bar`. Its text does not stand
# verbatim on one line, so the error points at the start of the scalar (the `>`), and the message
# is one line. Expected: rejected, exit code 2, one message at line 9, column 5:
#   folded-expression.yaml:9:5: in equation 2 'x^2 + y^2 = 1 + bar': unknown symbol 'bar'
name: folded-expression
variables: {x: [-2, 2], y: [-2, 2]}
equations:
  - x^2 - y = 0
  - >
    x^2 + y^2
    = 1 + bar
inputs: [x]
