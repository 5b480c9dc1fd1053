#include "singularis/planners/AtlasAStar.h"

namespace singularis::planners
{
    AtlasAStar::AtlasAStar(const ompl::base::SpaceInformationPtr &si) : AtlasPlanner(si, "AtlasAStar", false)
    {
    }
}
