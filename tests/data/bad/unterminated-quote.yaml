# Bad input: a quoted string without its closing quote (yaml-cpp would let it run to the end).
# Expected: rejected, exit code 2, one message at line 4, column 14 (1-based).
#   unterminated-quote.yaml:4:14
description: "a closed chain
name: unterminated-quote
variables: {x: [-1, 1], y: [-1, 1]}
equations: ['x^2 + y^2 - 0.25']
inputs: [x]
outputs: [y]
seed: {x: 0.3, y: 0.4}
