# Validity checking (issue 7): geometry, FCL collisions, box-set checkers, the `validity` command.
singularis_test(test_validity
  validity/GeometryTest.cpp
  validity/CollisionModelTest.cpp
  validity/BoxSetValidityCheckerTest.cpp
  LIBS singularis_state_spaces fcl)
singularis_test(test_validity_planning
  validity/ObstaclePlanningTest.cpp
  validity/SingularityBoxesPlanningTest.cpp
  LIBS singularis_plugins fcl)
singularis_test(test_validity_cli apps/ValidityCliTest.cpp)
add_dependencies(test_validity_cli singularis)
