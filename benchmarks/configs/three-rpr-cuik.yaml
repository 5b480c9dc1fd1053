# The YAML twin of three-rpr-cuik.cfg. The CuikSuite's 2-DOF 3-RPR assembly-mode change (examples/SingFree/3RPR.cuik).
problem:
  name: three-rpr-cuik
  world: ../planning/three-rpr-cuik.yaml
  statespace: [atlas, projected]
benchmark:
  time_limit: 10
  mem_limit: 4096
  run_count: 5
  output: three-rpr-cuik.log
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
