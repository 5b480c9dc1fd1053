find_package(GTest REQUIRED)
include(GoogleTest)

function(singularis_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE singularis_mechanisms GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SINGULARIS_MODELS_DIR="${PROJECT_SOURCE_DIR}/mechanisms/models"
    SINGULARIS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SINGULARIS_CLI="$<TARGET_FILE:singularis>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

singularis_test(test_solver solver/ExpressionTest.cpp solver/SystemTest.cpp solver/NewtonTest.cpp)
singularis_test(test_mechanisms mechanisms/FormulationTest.cpp mechanisms/ModelsTest.cpp mechanisms/VelocityTest.cpp
                mechanisms/BadInputTest.cpp)
singularis_test(test_cli apps/CliTest.cpp)
add_dependencies(test_cli singularis)
