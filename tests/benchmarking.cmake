# Benchmarks (issue 6): configs, path verification, the `benchmark` and `competition` commands.
singularis_test(test_benchmarking
  benchmarking/IniFileTest.cpp
  benchmarking/BenchmarkConfigTest.cpp
  benchmarking/PathVerificationTest.cpp
  LIBS singularis_benchmarking)
singularis_test(test_benchmark_cli apps/BenchmarkCliTest.cpp)
target_compile_definitions(test_benchmark_cli PRIVATE SINGULARIS_EXAMPLE_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/example_plugins")
add_dependencies(test_benchmark_cli singularis singularis_example_plugin)
target_compile_definitions(test_benchmarking PRIVATE SINGULARIS_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/benchmarks/configs")
target_compile_definitions(test_benchmark_cli PRIVATE SINGULARIS_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/benchmarks/configs"
                                                      SINGULARIS_REPORT_SCRIPT="${PROJECT_SOURCE_DIR}/benchmarks/scripts/report.py")
