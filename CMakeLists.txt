cmake_minimum_required(VERSION 3.16)
project(Singularis VERSION 0.1.0 LANGUAGES CXX)

# Singularis: singularity analysis and singularity-free planning of closed-chain mechanisms
# (Bohigas, Manubens, Ros 2017) on top of OMPL.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SINGULARIS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SINGULARIS_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(SINGULARIS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_compile_options(-Wall -Wextra)
if(SINGULARIS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Under ASan Eigen stops assuming that malloc is 16-byte aligned and allocates with its own
  # offset scheme in our (inlined) code, while Debian's libompl, built without ASan, frees the same
  # Eigen objects with plain free(): "attempting free on address which was not malloc()-ed".
  # ASan's malloc is 16-byte aligned on x86-64, as glibc's, so keep Eigen's assumption.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)
find_package(ompl REQUIRED)  # Debian's omplConfig.cmake defines variables, no imported target
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)

add_library(singularis_ompl INTERFACE)
target_include_directories(singularis_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(singularis_ompl INTERFACE ${OMPL_LIBRARIES} Eigen3::Eigen)

add_subdirectory(solver)
add_subdirectory(mechanisms)
add_subdirectory(state_spaces)
add_subdirectory(planners)
add_subdirectory(plugins)
add_subdirectory(benchmarking)
add_subdirectory(apps)

if(SINGULARIS_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(SINGULARIS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
