# Henderson's atlas (book Sect. 5.3) and the A*/GBF planners of Algorithm 5.1.
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
add_library(singularis_planners
  src/Polytope.cpp
  src/Chart.cpp
  src/Atlas.cpp
  src/AtlasPlanner.cpp
  src/AtlasAStar.cpp
  src/AtlasGBF.cpp
  src/ClearancePenalty.cpp
  src/PlannerSettings.cpp
  src/PlanningProblem.cpp
  src/PlanningContext.cpp
  src/HexapodCosts.cpp
  src/HexapodPlanning.cpp
)
target_include_directories(singularis_planners PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(singularis_planners SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
target_link_libraries(singularis_planners PUBLIC singularis_state_spaces singularis_ompl)
