find_package(Threads REQUIRED)

add_library(singularis_solver
  src/Expression.cpp
  src/ExpressionParser.cpp
  src/System.cpp
  src/ExpressionTape.cpp
  src/DenseLu.cpp
  src/Newton.cpp
  src/IntervalArithmetic.cpp
  src/IntervalEvaluation.cpp
  src/Polynomial.cpp
  src/QuadraticForm.cpp
  src/HC4.cpp
  src/LinearRelaxation.cpp
  src/NewtonCertification.cpp
  src/AffineElimination.cpp
  src/BranchAndPrune.cpp
)
target_include_directories(singularis_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(singularis_solver PUBLIC Eigen3::Eigen PRIVATE PkgConfig::CLP Threads::Threads)
