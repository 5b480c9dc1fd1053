# The unit circle written through a helper variable r = 10 x, declared auxiliary: branch and prune
# bounds the sides of x and y by sigma, not that of r (yaml-format.md, section 4.1).
name: auxiliary-circle
variables: {x: [-2, 2], y: [-2, 2], r: [-20, 20]}
equations:
  - r^2/100 + y^2 = 1
  - r - 10*x = 0
inputs: [y]
auxiliary: [r]
