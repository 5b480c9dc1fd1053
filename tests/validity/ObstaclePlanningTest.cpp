// Collision-aware planning on the 3-RRR (issue 7): the post of three-rrr-obstacle.yaml blocks the
// straight motion; the atlas planner and OMPL's RRTConnect go around it, re-checked by an
// independent FCL model at every densified state.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <gtest/gtest.h>

#include <ompl/base/spaces/constraint/ConstrainedStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "../mechanisms/TestModels.h"
#include "ThreeRrrSolids.h"
#include "singularis/planners/AtlasPlanner.h"
#include "singularis/plugins/ValidityCheckers.h"
#include "singularis/state_spaces/CSpaceConstraint.h"

using namespace singularis;

namespace
{
    /** Points about `step` apart along consecutive states, each projected onto the problem's slice
        of C by Newton (an independent CSpaceConstraint). */
    std::vector<Eigen::VectorXd> densify(const planners::PlanningProblem &problem, const std::vector<Eigen::VectorXd> &states,
                                         double step)
    {
        const state_spaces::CSpaceConstraint cspace(problem.file.formulation, planners::fixedEquations(problem),
                                                    state_spaces::Avoid::Forward, false);
        std::vector<Eigen::VectorXd> dense;
        for (std::size_t k = 0; k + 1 < states.size(); ++k)
        {
            const Eigen::VectorXd &a = states[k], &b = states[k + 1];
            const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
            for (int i = 0; i < n; ++i)
            {
                Eigen::VectorXd q = a + (b - a) * (static_cast<double>(i) / n);
                EXPECT_TRUE(cspace.project(q));
                dense.push_back(q);
            }
        }
        dense.push_back(states.back());
        return dense;
    }

    /** Densified states where the independent model finds a collision. */
    int collidingStates(const planners::PlanningProblem &problem, const std::vector<Eigen::VectorXd> &dense,
                        bool postOnly = false)
    {
        const test::ThreeRrrSolids solids;
        int colliding = 0;
        for (const Eigen::VectorXd &q : dense)
        {
            const auto found = solids.check(test::namedCoordinates(*problem.file.formulation, q)).collisions;
            bool hit = false;
            for (const std::string &pair : found)
                hit = hit || !postOnly || pair.find("post") != std::string::npos;
            colliding += hit;
        }
        return colliding;
    }

    /** Plans three-rrr-obstacle.yaml with a registered planner and its `validity: [fcl]`; the
        configurations of the path's states. */
    std::vector<Eigen::VectorXd> plan(const planners::PlanningProblem &problem, const std::string &plannerName)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(3);
        const plugins::PluginRegistry registry = plugins::builtinPlugins();
        planners::PlanningContext context = planners::makePlanningContext(problem, planners::ConstrainedSpaceType::Projected);
        plugins::installValidityCheckers(context, problem, registry);
        const auto planner = registry.planners().get(plannerName)(context.setup->getSpaceInformation());
        planners::configurePlanner(*planner, problem, context);
        context.setup->setPlanner(planner);
        EXPECT_EQ(context.setup->solve(15.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        ompl::geometric::PathGeometric path = context.setup->getSolutionPath();
        if (!dynamic_cast<planners::AtlasPlanner *>(planner.get()))
            path.interpolate();
        std::vector<Eigen::VectorXd> states;
        for (const ompl::base::State *s : path.getStates())
            states.push_back(context.constraint->configuration(*s->as<ompl::base::ConstrainedStateSpace::StateType>()));
        return states;
    }

    /** The smallest distance between checked bodies over the densified states (independent model). */
    double smallestClearance(const planners::PlanningProblem &problem, const std::vector<Eigen::VectorXd> &dense)
    {
        const test::ThreeRrrSolids solids;
        double clearance = INFINITY;
        for (const Eigen::VectorXd &q : dense)
            clearance = std::min(clearance, solids.check(test::namedCoordinates(*problem.file.formulation, q)).minDistance);
        return clearance;
    }

    void expectCollisionFree(const std::string &plannerName)
    {
        const planners::PlanningProblem problem = planners::loadPlanningProblem(test::modelPath("three-rrr-obstacle"));
        const std::vector<Eigen::VectorXd> states = plan(problem, plannerName);
        ASSERT_GE(states.size(), 2u);
        EXPECT_LT((states.front() - problem.startConfiguration).norm(), 1e-6);
        EXPECT_LT((states.back() - problem.goalConfiguration).norm(), 1e-6);
        const std::vector<Eigen::VectorXd> dense = densify(problem, states, 0.005);
        EXPECT_GT(dense.size(), 100u);
        EXPECT_EQ(collidingStates(problem, dense), 0);
    }
}

TEST(ObstaclePlanning, TheStraightLineHitsThePost)
{
    const planners::PlanningProblem problem = planners::loadPlanningProblem(test::modelPath("three-rrr-obstacle"));
    const auto dense = densify(problem, {problem.startConfiguration, problem.goalConfiguration}, 0.005);
    EXPECT_GT(collidingStates(problem, dense, true), 10);
    EXPECT_EQ(collidingStates(problem, {problem.startConfiguration, problem.goalConfiguration}), 0);
}

TEST(ObstaclePlanning, AtlasAStarPathIsCollisionFree)
{
    expectCollisionFree("atlas_astar");
}

TEST(ObstaclePlanning, RRTConnectPathIsCollisionFree)
{
    expectCollisionFree("RRTConnect");
}

TEST(ObstaclePlanning, AClearancePenaltyKeepsTheAtlasPathFartherFromCollisions)
{
    // three-rrr-obstacle.yaml with `collision_penalty` in its planning section.
    std::ifstream in(test::modelPath("three-rrr-obstacle"));
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    const std::string plot = "  plot: [out.x, out.y]";
    ASSERT_NE(yaml.find(plot), std::string::npos);
    yaml.replace(yaml.find(plot), plot.size(), "  collision_penalty: {weight: 20, clearance: 0.2}\n" + plot);
    const std::string path = testing::TempDir() + "/three-rrr-penalty.yaml";
    std::ofstream(path) << yaml;
    const planners::PlanningProblem penalised = planners::loadPlanningProblem(path);
    ASSERT_TRUE(penalised.clearancePenalty.has_value());
    EXPECT_DOUBLE_EQ(penalised.clearancePenalty->weight, 20.0);
    const planners::PlanningProblem plain = planners::loadPlanningProblem(test::modelPath("three-rrr-obstacle"));

    const auto plainDense = densify(plain, plan(plain, "atlas_astar"), 0.005);
    const auto penalisedDense = densify(penalised, plan(penalised, "atlas_astar"), 0.005);
    EXPECT_EQ(collidingStates(penalised, penalisedDense), 0);
    const double before = smallestClearance(plain, plainDense), after = smallestClearance(penalised, penalisedDense);
    RecordProperty("clearance_plain", std::to_string(before));
    RecordProperty("clearance_penalised", std::to_string(after));
    std::cout << "smallest clearance: " << before << " without the penalty, " << after << " with it\n";
    EXPECT_GT(after, 1.25 * before);
}
