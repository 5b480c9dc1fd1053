# OMPL constraints of the singularity-free manifold (book Sect. 5.2) and the C-space, with their
# validity checkers: the domain, FCL collisions, box sets (R-tree).
find_package(fcl 0.7 REQUIRED)
add_library(singularis_state_spaces
  src/VelocityDeterminant.cpp
  src/MinimumNormConstraint.cpp
  src/AffineElimination.cpp
  src/MechanismConstraint.cpp
  src/SingularityFreeConstraint.cpp
  src/WrenchFeasibleConstraint.cpp
  src/CSpaceConstraint.cpp
  src/ConfigurationValidityChecker.cpp
  src/DomainValidityChecker.cpp
  src/AllValidityChecker.cpp
  src/CollisionModel.cpp
  src/FclValidityChecker.cpp
  src/BoxSetValidityChecker.cpp
  src/BoxSetFile.cpp
)
target_include_directories(singularis_state_spaces PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(singularis_state_spaces PUBLIC singularis_mechanisms singularis_ompl
                      PRIVATE fcl Boost::headers nlohmann_json::nlohmann_json)
