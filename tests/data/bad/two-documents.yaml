# Test data: a valid mechanism followed by a second YAML document, which was silently ignored.
name: two-documents
variables: {x: [-2, 2], y: [-2, 2]}
equations:
  - x^2 + y^2 - 1 = 0
---
name: other
bogus: 1
