#pragma once

#include "singularis/planners/AtlasPlanner.h"

namespace singularis::planners
{
    /** Greedy Best-First on Henderson's atlas: Algorithm 5.1 with C_ST ≡ 0, so f = H_ST (5.16).
        Expands fewer charts than A* in open spaces, at the price of longer paths. Same parameters
        as AtlasAStar. */
    class AtlasGBF final : public AtlasPlanner
    {
    public:
        explicit AtlasGBF(const ompl::base::SpaceInformationPtr &si);
    };
}
