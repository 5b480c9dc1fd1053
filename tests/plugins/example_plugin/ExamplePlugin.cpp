// An external Singularis plugin, built as its own shared library: it adds OMPL's TRRT planner
// under the name `example_trrt`. The tests load it from a directory, as users load theirs.
#include <ompl/geometric/planners/rrt/TRRT.h>

#include "singularis/plugins/Plugin.h"

namespace
{
    void registerExamplePlugin(singularis::plugins::PluginRegistry &registry)
    {
        registry.planners().add(
            "example_trrt",
            [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<ompl::geometric::TRRT>(si); },
            "OMPL's TRRT, registered by an external example plugin");
    }
}

SINGULARIS_PLUGIN(registerExamplePlugin)
