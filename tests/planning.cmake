# Singularity-free planning (book ch. 5): constraints, atlas, planners, the `plan` command.
singularis_test(test_planning
  state_spaces/SingularityFreeConstraintTest.cpp
  state_spaces/AffineEliminationTest.cpp
  state_spaces/WrenchFeasibleConstraintTest.cpp
  planners/PolytopeTest.cpp
  planners/AtlasTest.cpp
  planners/AtlasPlannerTest.cpp
  planners/OmplPlannersTest.cpp
  planners/HexapodPlanningTest.cpp
  LIBS singularis_planners)
singularis_test(test_plan_cli apps/PlanCliTest.cpp)
add_dependencies(test_plan_cli singularis)
# The hexapod problems of Table 6.1 (book ch. 6), one test each.
singularis_test(test_hexapod_models planners/HexapodModelsTest.cpp LIBS singularis_planners singularis_plugins)
