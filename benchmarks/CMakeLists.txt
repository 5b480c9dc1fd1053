find_package(benchmark REQUIRED)
add_executable(bench_kinematics kinematics/KinematicsBenchmark.cpp)
target_link_libraries(bench_kinematics PRIVATE singularis_mechanisms benchmark::benchmark)
target_compile_definitions(bench_kinematics PRIVATE SINGULARIS_MODELS_DIR="${PROJECT_SOURCE_DIR}/mechanisms/models")
add_executable(bench_singularities singularities/SingularitiesBenchmark.cpp)
target_link_libraries(bench_singularities PRIVATE singularis_mechanisms)
target_compile_definitions(bench_singularities PRIVATE SINGULARIS_MODELS_DIR="${PROJECT_SOURCE_DIR}/mechanisms/models")
add_executable(bench_planning planning/PlanningBenchmark.cpp)
target_link_libraries(bench_planning PRIVATE singularis_benchmarking Boost::program_options)
target_compile_definitions(bench_planning PRIVATE SINGULARIS_MODELS_DIR="${PROJECT_SOURCE_DIR}/mechanisms/models"
                                                  SINGULARIS_PLANNING_BENCHMARKS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/planning")

add_executable(bench_solver solver/BranchAndPruneBenchmark.cpp)
target_link_libraries(bench_solver PRIVATE singularis_mechanisms benchmark::benchmark)
target_compile_definitions(bench_solver PRIVATE SINGULARIS_MODELS_DIR="${PROJECT_SOURCE_DIR}/mechanisms/models"
                                                SINGULARIS_SOLVER_BENCHMARKS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/solver")

add_executable(bench_validity validity/ValidityBenchmark.cpp)
target_link_libraries(bench_validity PRIVATE singularis_planners benchmark::benchmark)
target_compile_definitions(bench_validity PRIVATE SINGULARIS_MODELS_DIR="${PROJECT_SOURCE_DIR}/mechanisms/models")

add_executable(bench_hexapod hexapod/HexapodBenchmark.cpp)
target_link_libraries(bench_hexapod PRIVATE singularis_planners singularis_plugins Boost::program_options)
target_compile_definitions(bench_hexapod PRIVATE SINGULARIS_MODELS_DIR="${PROJECT_SOURCE_DIR}/mechanisms/models")
