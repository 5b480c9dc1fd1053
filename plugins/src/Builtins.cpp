#include "singularis/plugins/PluginRegistry.h"

namespace singularis::plugins
{
    PluginRegistry builtinPlugins()
    {
        PluginRegistry registry;
        registry.solvers().add("branch_and_prune", &solver::branchAndPrune,
                               "complete branch-and-prune with HC4 and CLP linear relaxations (book Algorithm 3.1)");
        return registry;
    }
}
