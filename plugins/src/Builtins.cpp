#include "singularis/plugins/PluginRegistry.h"

#include <tuple>

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include "singularis/planners/AtlasAStar.h"
#include "singularis/planners/AtlasGBF.h"
#include "singularis/plugins/ValidityCheckers.h"

namespace singularis::plugins
{
    namespace
    {
        template <typename P>
        void addPlanner(PluginRegistry &registry, const std::string &name, const std::string &description)
        {
            registry.planners().add(
                name, [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<P>(si); }, description);
        }
    }

    PluginRegistry builtinPlugins()
    {
        PluginRegistry registry;
        registry.solvers().add("branch_and_prune", &solver::branchAndPrune,
                               "complete branch-and-prune with HC4 and CLP linear relaxations (book Algorithm 3.1)");
        addPlanner<planners::AtlasAStar>(registry, "atlas_astar", "A* on Henderson's atlas (book Algorithm 5.1)");
        addPlanner<planners::AtlasGBF>(registry, "atlas_gbf", "Greedy Best-First on Henderson's atlas (Algorithm 5.1, C_ST = 0)");
        // OMPL's geometric planners, by their OMPL names (`--planner ompl:RRTConnect`).
        namespace og = ompl::geometric;
        addPlanner<og::RRTConnect>(registry, "RRTConnect", "OMPL bidirectional RRT");
        addPlanner<og::RRT>(registry, "RRT", "OMPL RRT");
        addPlanner<og::RRTstar>(registry, "RRTstar", "OMPL asymptotically optimal RRT*");
        addPlanner<og::KPIECE1>(registry, "KPIECE1", "OMPL KPIECE");
        addPlanner<og::BKPIECE1>(registry, "BKPIECE1", "OMPL bidirectional KPIECE");
        addPlanner<og::LBKPIECE1>(registry, "LBKPIECE1", "OMPL lazy bidirectional KPIECE");
        addPlanner<og::EST>(registry, "EST", "OMPL expansive space trees");
        addPlanner<og::BiEST>(registry, "BiEST", "OMPL bidirectional EST");
        addPlanner<og::SBL>(registry, "SBL", "OMPL single-query bidirectional lazy PRM");
        addPlanner<og::PRM>(registry, "PRM", "OMPL probabilistic roadmap");
        addPlanner<og::PRMstar>(registry, "PRMstar", "OMPL asymptotically optimal PRM*");
        addPlanner<og::LazyPRM>(registry, "LazyPRM", "OMPL lazy PRM");
        addPlanner<og::BITstar>(registry, "BITstar", "OMPL batch informed trees");
        addPlanner<og::FMT>(registry, "FMT", "OMPL fast marching tree");
        addPlanner<og::STRIDE>(registry, "STRIDE", "OMPL STRIDE (GNAT-guided EST)");
        // OMPL's constrained state spaces, by the names of the `space:` key and benchmark configs.
        for (const auto &[name, type, description] :
             {std::make_tuple("projected", planners::ConstrainedSpaceType::Projected, "OMPL ProjectedStateSpace"),
              std::make_tuple("atlas", planners::ConstrainedSpaceType::Atlas, "OMPL AtlasStateSpace"),
              std::make_tuple("tangent_bundle", planners::ConstrainedSpaceType::TangentBundle,
                              "OMPL TangentBundleStateSpace")})
            registry.spaces().add(
                name, [type = type](const planners::PlanningProblem &p) { return planners::makePlanningContext(p, type); },
                description);
        addBuiltinValidityCheckers(registry);
        return registry;
    }
}
