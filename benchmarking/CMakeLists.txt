# Benchmarks of planners: configs (OMPL.app INI or YAML), experiments through
# ompl::tools::Benchmark with path verification, .log files for Planner Arena.
add_library(singularis_benchmarking
  src/IniFile.cpp
  src/BenchmarkConfig.cpp
  src/PathVerification.cpp
  src/Experiment.cpp
  src/Summary.cpp
)
target_include_directories(singularis_benchmarking PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(singularis_benchmarking PUBLIC singularis_plugins singularis_planners singularis_ompl)
