#pragma once

#include "singularis/planners/AtlasPlanner.h"

namespace singularis::planners
{
    /** A* on Henderson's atlas (Algorithm 5.1): f = G_ST + H_ST (5.13) with the transition cost
        (5.15) and heuristic (5.16), both replaceable; returns the shortest chart path in M at
        this resolution. Parameters: r, epsilon, alpha, b_max, max_charts, max_memory, delta,
        full_atlas, threads. */
    class AtlasAStar final : public AtlasPlanner
    {
    public:
        explicit AtlasAStar(const ompl::base::SpaceInformationPtr &si);
    };
}
