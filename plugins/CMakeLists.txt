# Plugin registry (Boost.DLL) and the built-in plugins.
add_library(singularis_plugins
  src/PluginRegistry.cpp
  src/Builtins.cpp
  src/ValidityCheckers.cpp
)
target_include_directories(singularis_plugins PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(singularis_plugins PUBLIC BOOST_DLL_USE_STD_FS)
target_link_libraries(singularis_plugins PUBLIC singularis_solver singularis_planners Boost::headers singularis_ompl ${CMAKE_DL_LIBS})
