# Bad input: every variable is auxiliary, so no side would bound the box size sigma.
# Expected: rejected, exit code 2, one message at the 'auxiliary' list asking for at least one
# variable that is not auxiliary.
name: auxiliary-all
variables: {x: [-2, 2], y: [-2, 2]}
equations:
  - x^2 + y^2 = 1
auxiliary: [x, y]
