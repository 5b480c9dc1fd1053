find_package(GTest REQUIRED)
include(GoogleTest)

# Each test process gets a scratch directory of its own (TEST_TMPDIR, TMPDIR), removed at its end.
add_library(singularis_test_scratch OBJECT ScratchDirectory.cpp)
target_link_libraries(singularis_test_scratch PRIVATE GTest::gtest)

# singularis_test(NAME SOURCES... [LIBS libraries...])
function(singularis_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE singularis_mechanisms ${T_LIBS} singularis_test_scratch GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SINGULARIS_MODELS_DIR="${PROJECT_SOURCE_DIR}/mechanisms/models"
    SINGULARIS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SINGULARIS_CLI="$<TARGET_FILE:singularis>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

singularis_test(test_solver solver/DenseLuTest.cpp solver/ExpressionTest.cpp solver/ExpressionTapeTest.cpp solver/SystemTest.cpp solver/NewtonTest.cpp)
singularis_test(test_mechanisms mechanisms/FormulationTest.cpp mechanisms/ModelsTest.cpp mechanisms/VelocityTest.cpp
                mechanisms/BadInputTest.cpp mechanisms/HexapodTest.cpp)
singularis_test(test_cli apps/CliTest.cpp)
add_dependencies(test_cli singularis)

# Suites of the branch-and-prune solver, the singularity sets and the planners (one file each).
include(${CMAKE_CURRENT_SOURCE_DIR}/bnp.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/singularities.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/planning.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/validity.cmake OPTIONAL)

# The plugin registry, with an external example plugin built as its own shared library.
add_library(singularis_example_plugin MODULE plugins/example_plugin/ExamplePlugin.cpp)
target_link_libraries(singularis_example_plugin PRIVATE singularis_plugins)
set_target_properties(singularis_example_plugin PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/example_plugins)
singularis_test(test_plugins plugins/PluginRegistryTest.cpp LIBS singularis_plugins)
target_compile_definitions(test_plugins PRIVATE SINGULARIS_EXAMPLE_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/example_plugins")
add_dependencies(test_plugins singularis_example_plugin)

include(${CMAKE_CURRENT_SOURCE_DIR}/benchmarking.cmake OPTIONAL)
