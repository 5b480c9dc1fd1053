# The YAML twin of sinusoid.cfg. Book Sect. 5.4: the sinusoidal surface, (0, -4.325, -0.378) to (0, 4.325, -0.378), b_max 12.
problem:
  name: sinusoid
  world: ../../mechanisms/models/sinusoid-plan.yaml
  statespace: [atlas, projected]
benchmark:
  time_limit: 10
  mem_limit: 4096
  run_count: 5
  output: sinusoid.log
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
