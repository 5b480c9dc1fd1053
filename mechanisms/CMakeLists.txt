find_package(assimp REQUIRED)  # mesh shapes of the geometry section
add_library(singularis_mechanisms
  src/InputError.cpp
  src/Mechanism.cpp
  src/Formulation.cpp
  src/JointFormulation.cpp
  src/EquationFormulation.cpp
  src/Kinematics.cpp
  src/YamlReader.cpp
  src/MechanismFile.cpp
  src/SingularitySet.cpp
  src/SingularitySystem.cpp
  src/SingularityClassification.cpp
  src/BoxClustering.cpp
  src/SingularPoints.cpp
  src/Geometry.cpp
  src/Hexapod.cpp
  src/HexapodFile.cpp
  src/WrenchFeasibility.cpp
  src/TriangleMesh.cpp
)
target_include_directories(singularis_mechanisms PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(singularis_mechanisms PUBLIC singularis_solver yaml-cpp PRIVATE assimp::assimp)
