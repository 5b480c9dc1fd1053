# OMPL constraints of the singularity-free manifold (book Sect. 5.2) and the C-space, with their
# domain validity checker.
add_library(singularis_state_spaces
  src/VelocityDeterminant.cpp
  src/MechanismConstraint.cpp
  src/SingularityFreeConstraint.cpp
  src/CSpaceConstraint.cpp
  src/DomainValidityChecker.cpp
)
target_include_directories(singularis_state_spaces PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(singularis_state_spaces PUBLIC singularis_mechanisms singularis_ompl)
