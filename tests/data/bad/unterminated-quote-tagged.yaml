# Bad input: a tagged quoted string without its closing quote, on the last line (it loaded).
# Expected: rejected, exit code 2, one message at line 9, column 20 (1-based).
#   unterminated-quote-tagged.yaml:9:20
name: unterminated-quote-tagged
variables: {x: [-1, 1], y: [-1, 1]}
equations: ['x^2 + y^2 - 0.25']
inputs: [x]
outputs: [y]
description: !!str "a closed chain
