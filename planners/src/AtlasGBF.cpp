#include "singularis/planners/AtlasGBF.h"

namespace singularis::planners
{
    AtlasGBF::AtlasGBF(const ompl::base::SpaceInformationPtr &si) : AtlasPlanner(si, "AtlasGBF", true)
    {
    }
}
