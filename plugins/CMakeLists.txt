# Plugin registry and built-in plugins (branch_and_prune, atlas planners, fcl).
# The module has no sources yet: the registry comes with the first plugin.
add_library(singularis_plugins INTERFACE)
target_link_libraries(singularis_plugins INTERFACE singularis_state_spaces)
