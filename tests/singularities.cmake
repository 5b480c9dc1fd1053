# Singularity sets (book Sect. 2.1-2.4, 3.3-3.5): systems, classification, box clustering, points,
# sets solved by branch-and-prune, and the `singularis singularities` command.
singularis_test(test_singularities mechanisms/SingularitySystemTest.cpp mechanisms/ClassificationTest.cpp
                mechanisms/BoxClusteringTest.cpp mechanisms/SingularitySetsTest.cpp)
singularis_test(test_singularities_cli apps/SingularitiesCliTest.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_singularities_cli singularis)
