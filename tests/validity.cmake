# Validity checking (issue 7): geometry, FCL collisions, box-set checkers, the `validity` command.
singularis_test(test_validity
  validity/GeometryTest.cpp)
