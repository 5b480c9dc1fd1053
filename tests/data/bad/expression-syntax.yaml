# Bad input: the equation `x^2 + * y` has a syntax error: an operand is expected where `*` stands.
# Expected: rejected, exit code 2, one message at line 7, column 11 (1-based):
#   expression-syntax.yaml:7:11: syntax error in expression: unexpected '*' (column of '*'; the scalar itself starts at column 5)
name: expression-syntax
variables: {x: [-2, 2], y: [-2, 2]}
equations:
  - x^2 + * y
