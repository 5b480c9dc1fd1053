# The YAML twin of three-rrr.cfg. Book Sect. 5.4, Example 1: the 3-RRR at constant orientation, P7 (0.4, 0.6) to (1.4, 1.5), mode (+,+,-).
problem:
  name: three-rrr
  world: ../../mechanisms/models/three-rrr-plan.yaml
  statespace: [atlas, projected]
benchmark:
  time_limit: 10
  mem_limit: 4096
  run_count: 5
  output: three-rrr.log
  save_paths: none
  simplify: false
planner:
  - atlas_astar
  - atlas_gbf
  - rrtconnect
  - rrt
  - kpiece1
  - prm
  - bitstar
