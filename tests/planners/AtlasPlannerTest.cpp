// Algorithm 5.1 on the book's case studies (Sect. 5.4).
#include <gtest/gtest.h>

#include <limits>
#include <queue>
#include <type_traits>

#include <unistd.h>

#include <ompl/util/Console.h>

#include "PlanningTestUtils.h"
#include "singularis/planners/AtlasAStar.h"
#include "singularis/planners/AtlasGBF.h"
#include "singularis/planners/PlanningContext.h"
#include "singularis/planners/PlanningProblem.h"
#include "singularis/state_spaces/CSpaceConstraint.h"
#include "singularis/state_spaces/SingularityFreeConstraint.h"

using namespace singularis;

namespace
{
    struct Sinusoid
    {
        mechanisms::MechanismFile file = test::loadModel("sinusoid");
        Eigen::VectorXd qs = test::configuration(file, {{"q2", -4.325}, {"q3", -0.378}});
        Eigen::VectorXd qg = test::configuration(file, {{"q2", 4.325}, {"q3", -0.378}});
    };

    struct ThreeRRR
    {
        ThreeRRR()
        {
            mechanisms::checkMobility(file);
            fixed = file.formulation->fixingEquations({{"out.theta", 0.0}});
        }
        mechanisms::MechanismFile file = test::loadModel("three-rrr-base");
        std::vector<solver::Expression> fixed;
        /** Working mode (σ1, σ2, σ3): signs of the leg triangles, i.e. of sin of the elbow joints. */
        std::array<int, 3> mode(const Eigen::VectorXd &q) const
        {
            std::array<int, 3> s{};
            for (int i = 0; i < 3; ++i)
                s[i] = std::sin(file.formulation->coordinateValue(
                           file.formulation->coordinateIndex("J" + std::to_string(i + 4)), q)) > 0 ? 1 : -1;
            return s;
        }
    };

    template <typename Planner>
    std::shared_ptr<Planner> atlasPlanner(const std::shared_ptr<ompl::geometric::SimpleSetup> &ss, double r, double epsilon)
    {
        auto planner = std::make_shared<Planner>(ss->getSpaceInformation());
        planner->setRadius(r);
        planner->setEpsilon(epsilon);
        ss->setPlanner(planner);
        return planner;
    }

    class Quiet : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
    };
    using AtlasAStar = Quiet;
    using AtlasGBF = Quiet;
    using AtlasPlanner = Quiet;

    /** A bundled planning problem on ProjectedStateSpace with its own planner type. */
    template <typename Planner>
    std::pair<planners::PlanningContext, std::shared_ptr<Planner>> bundledProblem(const std::string &name,
                                                                                planners::PlanningProblem &problem)
    {
        problem = planners::loadPlanningProblem(test::modelPath(name));
        planners::PlanningContext context = planners::makePlanningContext(problem, planners::ConstrainedSpaceType::Projected);
        auto planner = std::make_shared<Planner>(context.setup->getSpaceInformation());
        planners::configurePlanner(*planner, problem, context);
        context.setup->setPlanner(planner);
        return {context, planner};
    }

    /** The checks of Sect. 5.4 on a solved path: on M, clear of the locus by 1/b_max, never changing
        the sign of det, also between states. */
    void expectSingularityFree(const planners::PlanningProblem &problem, const planners::PlanningContext &context,
                               const std::vector<Eigen::VectorXd> &states)
    {
        const test::PathCheck c = test::checkPath(*context.constraint, planners::fixedEquations(problem), states);
        EXPECT_LT(c.maxResidual, 1e-8);
        EXPECT_GE(c.minAbsDet, (1.0 - 1e-9) / problem.bMax);
        EXPECT_EQ(c.offBranch, 0);
        EXPECT_EQ(c.denseOffBranch, 0);
        EXPECT_LT((states.front() - context.start).norm(), 1e-9);
        EXPECT_LT((states.back() - context.goal).norm(), 1e-9);
    }
}

TEST_F(AtlasAStar, SinusoidPathNeverChangesSignOfDet)  // Sect. 5.4, Fig. 5.6
{
    Sinusoid p;
    auto constraint = std::make_shared<state_spaces::SingularityFreeConstraint>(p.file.formulation, 12.0);
    const int sign = constraint->determinant(p.qs) > 0 ? 1 : -1;
    auto ss = test::constrainedSetup(constraint, constraint->lift(p.qs), constraint->lift(p.qg), sign);
    auto planner = atlasPlanner<planners::AtlasAStar>(ss, 0.25, 0.25);
    ASSERT_EQ(ss->solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto states = test::pathStates(ss->getSolutionPath());
    const test::PathCheck c = test::checkPath(*constraint, {}, states, 20);
    EXPECT_LT(c.maxResidual, 1e-8);
    EXPECT_GE(c.minAbsDet, 1.0 / 12.0);
    EXPECT_EQ(c.offBranch, 0);
    EXPECT_EQ(c.denseOffBranch, 0);
    EXPECT_LE(c.maxStep, planner->getDelta() + 1e-12);
    EXPECT_LT((states.front() - constraint->lift(p.qs)).norm(), 1e-9);
    EXPECT_LT((states.back() - constraint->lift(p.qg)).norm(), 1e-9);
    // The search is a part of solve(): the start and goal charts and the refinement are not in it.
    EXPECT_GT(planner->searchSeconds(), 0.0);
    EXPECT_LT(planner->searchSeconds(), planner->solveSeconds());
    EXPECT_LE(planner->solveSeconds(), ss->getLastPlanComputationTime());
    std::cout << "charts " << planner->atlas()->chartCount() << " time " << ss->getLastPlanComputationTime()
              << " states " << states.size() << " length " << ss->getSolutionPath().length() << "\n";
}

TEST_F(AtlasAStar, SinusoidShortestPathOnCCrossesTheSingularityLocusTwice)  // Sect. 5.4
{
    Sinusoid p;
    auto constraint = std::make_shared<state_spaces::CSpaceConstraint>(p.file.formulation);
    auto ss = test::constrainedSetup(constraint, p.qs, p.qg, 0);
    auto planner = atlasPlanner<planners::AtlasAStar>(ss, 0.25, 0.25);
    ASSERT_EQ(ss->solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto states = test::pathStates(ss->getSolutionPath());
    const test::PathCheck c = test::checkPath(*constraint, {}, states);
    EXPECT_LT(c.maxResidual, 1e-8);
    // It crosses the ring β(q2² + q3²) = π of S_f twice (det changes sign there); along
    // q3 ≈ −0.378 the chart path may also graze the other branch of S_f, q3 = 0, an even number
    // of times.
    int ringCrossings = 0;
    for (std::size_t k = 1; k < states.size(); ++k)
    {
        auto ring = [](const Eigen::VectorXd &q) { return std::sin(0.25 * (q[1] * q[1] + q[2] * q[2])); };
        ringCrossings += ring(states[k]) * ring(states[k - 1]) < 0;
    }
    EXPECT_EQ(ringCrossings, 2);
    EXPECT_GE(c.signChanges, 2);
    EXPECT_EQ(c.signChanges % 2, 0);
    std::cout << "charts " << planner->atlas()->chartCount() << " time " << ss->getLastPlanComputationTime()
              << " length " << ss->getSolutionPath().length() << "\n";
}

TEST_F(AtlasGBF, SinusoidPathIsSingularityFreeToo)
{
    planners::PlanningProblem problem;
    auto [context, planner] = bundledProblem<planners::AtlasGBF>("sinusoid-plan", problem);
    ASSERT_EQ(context.setup->solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    expectSingularityFree(problem, context, test::pathStates(context.setup->getSolutionPath()));
}

TEST_F(AtlasAStar, ThreeRRRConstantOrientationQueryIsSolvedAtThetaZero)  // Sect. 5.4, Example 1, Fig. 5.9
{
    ThreeRRR rrr;
    planners::PlanningProblem problem;
    auto [context, planner] = bundledProblem<planners::AtlasAStar>("three-rrr-plan", problem);
    EXPECT_EQ(rrr.mode(problem.startConfiguration), (std::array<int, 3>{1, 1, -1}));
    EXPECT_EQ(rrr.mode(problem.goalConfiguration), (std::array<int, 3>{1, 1, -1}));
    ASSERT_EQ(context.setup->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto states = test::pathStates(context.setup->getSolutionPath());
    expectSingularityFree(problem, context, states);
    for (const auto &x : states)
        EXPECT_NEAR(rrr.file.formulation->coordinateValue(rrr.file.formulation->coordinateIndex("out.theta"),
                                                          context.constraint->configuration(x)),
                    0.0, 1e-9);
}

TEST_F(AtlasAStar, ThreeRRRRotatesThePlatformAndChangesTheWorkingModeOfTwoLegs)  // Sect. 5.4, Example 2, Fig. 5.13
{
    ThreeRRR rrr;
    planners::PlanningProblem problem;
    auto [context, planner] = bundledProblem<planners::AtlasAStar>("three-rrr-mode-change", problem);
    EXPECT_EQ(context.constraint->getManifoldDimension(), 3u);
    ASSERT_EQ(context.setup->solve(30.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto states = test::pathStates(context.setup->getSolutionPath());
    expectSingularityFree(problem, context, states);
    // The legs whose working mode differs between start and goal, and the modes met on the way.
    const auto &c = *context.constraint;
    const auto first = rrr.mode(c.configuration(states.front())), last = rrr.mode(c.configuration(states.back()));
    int changed = 0;
    for (int i = 0; i < 3; ++i)
        changed += first[i] != last[i];
    EXPECT_EQ(changed, 2);
    const int theta = rrr.file.formulation->coordinateIndex("out.theta");
    double turned = 0.0;
    for (const auto &x : states)
        turned = std::max(turned, std::abs(rrr.file.formulation->coordinateValue(theta, c.configuration(x))));
    EXPECT_GE(turned, 0.6 - 1e-9);
}

TEST_F(AtlasAStar, ThreeRRRQueryAcrossTheSingularityLocusHasNoPath)  // Algorithm 5.1, line 35
{
    planners::PlanningProblem problem;
    auto [context, planner] = bundledProblem<planners::AtlasAStar>("three-rrr-disconnected", problem);
    const auto &c = *context.constraint;
    EXPECT_LT(c.determinant(c.configuration(context.start)) * c.determinant(c.configuration(context.goal)), 0.0);
    const auto status = context.setup->solve(30.0);
    EXPECT_EQ(status, ompl::base::PlannerStatus::ABORT);
    EXPECT_TRUE(planner->noPathProved());
    EXPECT_TRUE(context.setup->getProblemDefinition()->hasSolutionNonExistenceProof());
    // Every chart of the start's component is closed: the atlas is complete there.
    const planners::Atlas &atlas = *planner->atlas();
    for (std::size_t i = 2; i < atlas.chartCount(); ++i)  // chart 1, the goal's, is alone on its component
        EXPECT_TRUE(atlas.chart(static_cast<int>(i)).closed()) << i;
    EXPECT_TRUE(atlas.chart(0).closed());
    EXPECT_LT(context.setup->getLastPlanComputationTime(), 10.0);
}

TEST_F(AtlasPlanner, StopsAtTheTimeLimitAndTheChartLimitWithTimeout)
{
    planners::PlanningProblem problem;
    auto [context, planner] = bundledProblem<planners::AtlasAStar>("three-rrr-mode-change", problem);
    EXPECT_EQ(context.setup->solve(0.02), ompl::base::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(planner->noPathProved());
    context.setup->clear();
    planner->setMaxCharts(50);
    EXPECT_EQ(context.setup->solve(30.0), ompl::base::PlannerStatus::TIMEOUT);
    EXPECT_LE(planner->atlas()->chartCount(), 50u);
    EXPECT_FALSE(planner->noPathProved());
}

TEST_F(AtlasPlanner, MaxMemoryCountsTheSearchStateWithTheCharts)
{
    planners::PlanningProblem problem;
    auto [context, planner] = bundledProblem<planners::AtlasAStar>("sinusoid-plan", problem);
    planner->setMaxMemory(0.0);
    ASSERT_EQ(context.setup->solve(30.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const std::size_t charts = planner->atlas()->chartCount(), chartBytes = planner->atlas()->memoryBytes();
    EXPECT_EQ(planner->limitReached(), "");

    // The same search bounded a little above what its charts hold at the end: with its own state
    // (G, f, parents and marks of every chart, the open heap) it passes the bound by the goal's
    // pop at the latest, while the charts alone never reach it.
    const std::size_t bound = chartBytes + 64;
    context.setup->clear();
    planner->setMaxMemory(static_cast<double>(bound) / planners::AtlasPlanner::kMegabyte);
    EXPECT_EQ(context.setup->solve(30.0), ompl::base::PlannerStatus::TIMEOUT);
    EXPECT_EQ(planner->limitReached(), "max_memory");
    EXPECT_LE(planner->atlas()->chartCount(), charts);
    EXPECT_LT(planner->atlas()->memoryBytes(), bound);
    EXPECT_FALSE(planner->noPathProved());
}

TEST_F(AtlasPlanner, FullAtlasAnswersLaterQueriesWithoutNewCharts)  // Sect. 5.3.3, "milliseconds"
{
    planners::PlanningProblem problem;
    auto [context, planner] = bundledProblem<planners::AtlasAStar>("sinusoid-plan", problem);
    planner->setFullAtlas(true);
    ASSERT_EQ(context.setup->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const std::size_t charts = planner->atlas()->chartCount();
    for (std::size_t i = 0; i < charts; ++i)
        ASSERT_TRUE(planner->atlas()->chart(static_cast<int>(i)).closed());
    expectSingularityFree(problem, context, test::pathStates(context.setup->getSolutionPath()));

    // A second query inside the same component: (q2, q3) = (0, -4.2), on the far side of the ring.
    const Eigen::VectorXd q = test::configuration(problem.file, {{"q2", 0.0}, {"q3", -4.2}});
    ompl::base::ScopedState<> goal(context.setup->getStateSpace());
    goal->as<ompl::base::ConstrainedStateSpace::StateType>()->copy(context.constraint->lift(q));
    context.setup->setGoalState(goal);
    context.setup->getProblemDefinition()->clearSolutionPaths();
    ASSERT_EQ(context.setup->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner->atlas()->chartCount(), charts);
    EXPECT_LT(context.setup->getLastPlanComputationTime(), 0.5);
    const auto states = test::pathStates(context.setup->getSolutionPath());
    EXPECT_LT((states.back() - context.constraint->lift(q)).norm(), 1e-9);
    const test::PathCheck c = test::checkPath(*context.constraint, {}, states);
    EXPECT_EQ(c.offBranch + c.denseOffBranch, 0);
    EXPECT_LT(c.maxResidual, 1e-8);
}

TEST_F(AtlasPlanner, DeclaresItsParametersByName)
{
    planners::PlanningProblem problem;
    auto [context, planner] = bundledProblem<planners::AtlasGBF>("sinusoid-plan", problem);
    for (const char *name : {"r", "epsilon", "alpha", "b_max", "max_charts", "max_memory", "delta", "full_atlas", "threads"})
        EXPECT_TRUE(planner->params().hasParam(name)) << name;
    EXPECT_TRUE(planner->params().setParam("r", "0.3"));
    EXPECT_DOUBLE_EQ(planner->getRadius(), 0.3);
    EXPECT_TRUE(planner->params().setParam("max_charts", "1234"));
    EXPECT_EQ(planner->getMaxCharts(), 1234u);
    // max_memory: half the memory the process may use unless set, in MB (at most half the
    // physical memory; a container's limit may be lower).
    const double half = static_cast<double>(sysconf(_SC_PHYS_PAGES) / 2) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
    EXPECT_LE(planner->getMaxMemory(), half / (1024.0 * 1024.0) + 1.0);
    EXPECT_GT(planner->getMaxMemory(), 64.0);
    EXPECT_TRUE(planner->params().setParam("max_memory", "64"));
    EXPECT_DOUBLE_EQ(planner->getMaxMemory(), 64.0);
    EXPECT_THROW(planner->setMaxMemory(-1.0), ompl::Exception);
}

TEST_F(AtlasAStar, UsesThePluggableTransitionCostAndHeuristic)  // (5.14)–(5.16)
{
    planners::PlanningProblem problem;
    auto [context, planner] = bundledProblem<planners::AtlasAStar>("sinusoid-plan", problem);
    // Distances in q only (b left out), as ch. 6 will use its own geodesics.
    int costCalls = 0, heuristicCalls = 0;
    const int nq = context.constraint->coordinateDimension();
    planner->setTransitionCost([&](const Eigen::VectorXd &a, const Eigen::VectorXd &b) {
        ++costCalls;
        return (a.head(nq) - b.head(nq)).norm();
    });
    planner->setHeuristic([&](const Eigen::VectorXd &a, const Eigen::VectorXd &goal) {
        ++heuristicCalls;
        return (a.head(nq) - goal.head(nq)).norm();
    });
    ASSERT_EQ(context.setup->solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(costCalls, 0);
    EXPECT_GT(heuristicCalls, 0);
    expectSingularityFree(problem, context, test::pathStates(context.setup->getSolutionPath()));
}

TEST_F(AtlasAStar, OneDegreeOfFreedomCSpaceIsExpandedAlongTheCurve)
{
    // A 1-D manifold: the four-bar's crank from A = 1.0472 to A = 2.5 on its open circuit. Each
    // chart must expand from both ends of its domain [−r, r] (they lie on the ball B_i).
    planners::PlanningProblem problem = planners::loadPlanningProblem(std::string(SINGULARIS_TEST_DATA_DIR) + "/four-bar-plan.yaml");
    planners::PlanningContext context = planners::makePlanningContext(problem, planners::ConstrainedSpaceType::Projected);
    auto planner = std::make_shared<planners::AtlasAStar>(context.setup->getSpaceInformation());
    planners::configurePlanner(*planner, problem, context);
    context.setup->setPlanner(planner);
    ASSERT_EQ(context.setup->solve(60.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(planner->atlas()->chartCount(), 5u);
    const std::vector<Eigen::VectorXd> states = test::pathStates(context.setup->getSolutionPath());
    const test::PathCheck c = test::checkPath(*context.constraint, planners::fixedEquations(problem), states);
    EXPECT_LT(c.maxResidual, 1e-8);
    EXPECT_LE(c.maxStep, 2.0 * problem.delta);
    EXPECT_LT((states.front() - context.start).norm(), 1e-9);
    EXPECT_LT((states.back() - context.goal).norm(), 1e-9);
    // The crank turns by 1.45 rad: many states δ apart, not a jump.
    EXPECT_GT(states.size(), 10u);
}

TEST_F(AtlasAStar, AGoalInTheStartChartBehindAWallGetsItsOwnChart)
{
    // The goal lies within r of the start, so the path is first tried through the start chart
    // alone; a wall across that segment (invalid states, thicker than the states' spacing) makes
    // its refinement fail, and the planner must then search around it from a chart of its own.
    Sinusoid p;
    const Eigen::VectorXd qg = test::configuration(p.file, {{"q2", -4.30}, {"q3", -0.378}});
    auto constraint = std::make_shared<state_spaces::SingularityFreeConstraint>(p.file.formulation, 12.0);
    const int sign = constraint->determinant(p.qs) > 0 ? 1 : -1;
    auto ss = test::constrainedSetup(constraint, constraint->lift(p.qs), constraint->lift(qg), sign);
    const auto domain = std::make_shared<state_spaces::DomainValidityChecker>(ss->getSpaceInformation(), constraint, sign);
    const auto inWall = [](const Eigen::VectorXd &x) { return x[1] > -4.32 && x[1] < -4.31 && std::abs(x[2] + 0.378) < 0.05; };
    ss->setStateValidityChecker([domain, inWall](const ompl::base::State *s) {
        return domain->isValid(s) && !inWall(*s->as<ompl::base::ConstrainedStateSpace::StateType>());
    });
    auto planner = atlasPlanner<planners::AtlasAStar>(ss, 0.1, 0.1);
    planner->setDelta(0.002);
    ASSERT_EQ(ss->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto states = test::pathStates(ss->getSolutionPath());
    EXPECT_GT(planner->atlas()->chartCount(), 1u);
    for (const auto &x : states)
        EXPECT_FALSE(inWall(x)) << x.transpose();
    const test::PathCheck c = test::checkPath(*constraint, {}, states);
    EXPECT_LT(c.maxResidual, 1e-8);
    EXPECT_EQ(c.offBranch, 0);
    EXPECT_LT((states.back() - constraint->lift(qg)).norm(), 1e-9);
}

namespace
{
    /** The cost (5.15) of the shortest chart path from `start` to `goal` in the final chart graph,
        without the discarded transitions and the charts outside D (Dijkstra). */
    double shortestChartPathCost(const planners::AtlasPlanner &planner, int start, int goal)
    {
        const planners::Atlas &atlas = *planner.atlas();
        std::vector<double> cost(atlas.chartCount(), std::numeric_limits<double>::infinity());
        using Entry = std::pair<double, int>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        cost[start] = 0.0;
        open.emplace(0.0, start);
        while (!open.empty())
        {
            const auto [c, i] = open.top();
            open.pop();
            if (c > cost[i])
                continue;
            for (int j : atlas.chart(i).neighbours())
            {
                const double g = c + (atlas.chart(i).centre() - atlas.chart(j).centre()).norm();
                if (atlas.chart(j).inDomain() && !planner.transitionDiscarded(i, j) && g < cost[j])
                {
                    cost[j] = g;
                    open.emplace(g, j);
                }
            }
        }
        return cost[goal];
    }

    /** The sinusoid's query with a thin wall (thicker than δ, thinner than the charts' spacing,
        so that charts lie on both sides of it) across the band around the ring, through the point
        where the unobstructed path crosses q2 = 0 (q3 ≈ −3.60): transitions across the wall must
        fail their refinement and be discarded, and the path must go past the wall's end. */
    template <typename Planner>
    void expectThePathGoesPastTheThinWall()
    {
        planners::PlanningProblem problem;
        auto [context, planner] = bundledProblem<Planner>("sinusoid-plan", problem);
        const auto inWall = [](const Eigen::VectorXd &x) { return std::abs(x[1]) < 0.05 && x[2] > -3.66 && x[2] < -3.40; };
        const ompl::base::StateValidityCheckerPtr checker = context.setup->getSpaceInformation()->getStateValidityChecker();
        context.setup->setStateValidityChecker([checker, inWall](const ompl::base::State *s) {
            return checker->isValid(s) && !inWall(*s->as<ompl::base::ConstrainedStateSpace::StateType>());
        });
        ASSERT_EQ(context.setup->solve(30.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        EXPECT_GT(planner->discardedTransitionCount(), 0u);
        const std::vector<Eigen::VectorXd> states = test::pathStates(context.setup->getSolutionPath());
        expectSingularityFree(problem, context, states);
        int crossings = 0;
        for (std::size_t k = 0; k < states.size(); ++k)
        {
            EXPECT_FALSE(inWall(states[k])) << states[k].transpose();
            if (k > 0 && states[k - 1][1] * states[k][1] <= 0.0)
            {
                ++crossings;
                EXPECT_TRUE(states[k][2] <= -3.66 || states[k][2] >= -3.40) << states[k].transpose();
            }
        }
        EXPECT_GE(crossings, 1);
        if constexpr (std::is_same_v<Planner, planners::AtlasAStar>)
        {
            // A* resumed after each discarded transition still returns a shortest chart path.
            const std::vector<int> &charts = planner->chartPath();
            double cost = 0.0;
            for (std::size_t k = 0; k + 1 < charts.size(); ++k)
                cost += (planner->atlas()->chart(charts[k]).centre() - planner->atlas()->chart(charts[k + 1]).centre()).norm();
            EXPECT_NEAR(cost, shortestChartPathCost(*planner, charts.front(), charts.back()), 1e-9 * cost);
        }
    }
}

TEST_F(AtlasAStar, TransitionsThroughAThinWallAreDiscardedAndTheSearchGoesOnAroundIt)
{
    expectThePathGoesPastTheThinWall<planners::AtlasAStar>();
}

TEST_F(AtlasGBF, TransitionsThroughAThinWallAreDiscardedAndTheSearchGoesOnAroundIt)
{
    expectThePathGoesPastTheThinWall<planners::AtlasGBF>();
}
