# The YAML twin of three-rrr-mode-change.cfg. Book Sect. 5.4, Example 2: the 3-RRR rotates 0 to 0.6 rad and legs 1 and 2 change working mode.
problem:
  name: three-rrr-mode-change
  world: ../../mechanisms/models/three-rrr-mode-change.yaml
  statespace: [atlas, projected]
benchmark:
  time_limit: 10
  mem_limit: 4096
  run_count: 5
  output: three-rrr-mode-change.log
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
