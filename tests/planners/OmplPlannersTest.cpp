// OMPL's own planners on the singularity-free manifold M (Sect. 5.2) through its constrained spaces.
#include <gtest/gtest.h>

#include <ompl/base/spaces/constraint/AtlasStateSpace.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>
#include <ompl/base/spaces/constraint/TangentBundleStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "PlanningTestUtils.h"
#include "singularis/planners/PlanningContext.h"
#include "singularis/planners/PlanningProblem.h"

using namespace singularis;

namespace
{
    void solveSinusoidWithRRTConnect(planners::ConstrainedSpaceType type)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(42);
        const planners::PlanningProblem problem = planners::loadPlanningProblem(test::modelPath("sinusoid-plan"));
        planners::PlanningContext context = planners::makePlanningContext(problem, type);
        auto planner = std::make_shared<ompl::geometric::RRTConnect>(context.setup->getSpaceInformation());
        planners::configurePlanner(*planner, problem, context);
        context.setup->setPlanner(planner);
        ASSERT_EQ(context.setup->solve(20.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        ompl::geometric::PathGeometric path = context.setup->getSolutionPath();
        path.interpolate();  // the dense geodesic, states about delta apart
        const auto states = test::pathStates(path);
        ASSERT_GE(states.size(), 10u);
        const test::PathCheck c = test::checkPath(*context.constraint, {}, states, 20);
        EXPECT_LT(c.maxResidual, 1e-8);
        EXPECT_GE(c.minAbsDet, (1.0 - 1e-9) / problem.bMax);
        EXPECT_EQ(c.offBranch, 0);
        EXPECT_EQ(c.denseOffBranch, 0);
        EXPECT_LT((states.front() - context.start).norm(), 1e-9);
        EXPECT_LT((states.back() - context.goal).norm(), 1e-9);
    }
}

TEST(OmplPlanners, RRTConnectOnAtlasStateSpaceSolvesTheSinusoid)
{
    solveSinusoidWithRRTConnect(planners::ConstrainedSpaceType::Atlas);
}

TEST(OmplPlanners, RRTConnectOnProjectedStateSpaceSolvesTheSinusoid)
{
    solveSinusoidWithRRTConnect(planners::ConstrainedSpaceType::Projected);
}

TEST(OmplPlanners, RRTConnectOnTangentBundleStateSpaceSolvesTheSinusoid)
{
    solveSinusoidWithRRTConnect(planners::ConstrainedSpaceType::TangentBundle);
}
