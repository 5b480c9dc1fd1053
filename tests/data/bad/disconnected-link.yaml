# Bad input: link `spare` is listed in `links` but no joint connects it to the ground.
# Expected: rejected, exit code 2, one message at line 6, column 41 (1-based):
#   disconnected-link.yaml:6:41: link 'spare' is not connected to the ground (its entry in links)
name: disconnected-link
kind: planar
links: [ground, crank, coupler, rocker, spare]
joints:
  - {name: A, type: revolute, between: [ground, crank], at: {ground: [0, 0], crank: [0, 0]}, actuated: true}
  - {name: B, type: revolute, between: [crank, coupler], at: {crank: [1, 0], coupler: [0, 0]}}
  - {name: C, type: revolute, between: [coupler, rocker], at: {coupler: [3.5, 0], rocker: [3, 0]}}
  - {name: D, type: revolute, between: [ground, rocker], at: {ground: [3, 0], rocker: [0, 0]}}
