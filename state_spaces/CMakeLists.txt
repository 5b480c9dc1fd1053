# OMPL constraints (SingularityFreeConstraint, WrenchFeasibleConstraint) and box-set validity checkers.
# The module has no sources yet: its constraint classes come with the planning issues.
add_library(singularis_state_spaces INTERFACE)
target_link_libraries(singularis_state_spaces INTERFACE singularis_mechanisms)
