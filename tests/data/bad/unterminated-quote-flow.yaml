# Bad input: an unclosed quote inside a flow sequence, in a file without a final newline.
# Expected: rejected, exit code 2, one message at line 5, column 13 (1-based).
#   unterminated-quote-flow.yaml:5:13
name: unterminated-quote-flow
equations: ['x^2 + y^2 - 0.25]
variables: {x: [-1, 1], y: [-1, 1]}
inputs: [x]
outputs: [y]