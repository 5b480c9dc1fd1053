# Henderson atlas and the A*/GBF planners of book ch. 5 (the module has no sources yet).
add_library(singularis_planners INTERFACE)
target_link_libraries(singularis_planners INTERFACE singularis_state_spaces)
