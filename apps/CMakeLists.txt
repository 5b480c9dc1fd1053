add_executable(singularis
  singularis.cpp
  src/CheckCommand.cpp
  src/CommandLine.cpp
  src/SolveConfigCommand.cpp
  src/OutputFile.cpp
  src/InterruptWatcher.cpp
  src/PlanCommand.cpp
  src/PlanPlot.cpp
  src/HexapodPlanCommand.cpp
  src/WrenchSliceCommand.cpp
  src/SingularitiesCommand.cpp
  src/DemoCommand.cpp
  src/BenchmarkCommand.cpp
  src/ValidityCommand.cpp
  src/FileValidity.cpp
  src/Portrait.cpp
  src/PortraitProjection.cpp
  src/PortraitSvg.cpp
  src/PortraitHtml.cpp
)
target_include_directories(singularis PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(singularis PRIVATE singularis_mechanisms Boost::program_options nlohmann_json::nlohmann_json)
target_link_libraries(singularis PRIVATE singularis_plugins singularis_planners singularis_benchmarking)
target_compile_definitions(singularis PRIVATE SINGULARIS_MODELS_DIR="${PROJECT_SOURCE_DIR}/mechanisms/models"
                                             SINGULARIS_REPORT_SCRIPT="${PROJECT_SOURCE_DIR}/benchmarks/scripts/report.py")
