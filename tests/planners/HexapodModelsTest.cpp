// The bundled hexapod problems of book Table 6.1 beyond the Hexacrane sphere task: each is planned
// with the planner its file names, and every state of the path is re-checked independently of the
// planner's equations: leg lengths, 500 wrenches of the ellipsoid's surface solved by J f = w
// (mechanisms::checkWrenchFeasibility), the sign of det J, the pose constraints (6.14)-(6.15).
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include <ompl/base/spaces/constraint/ConstrainedStateSpace.h>
#include <ompl/util/Console.h>

#include "singularis/mechanisms/WrenchFeasibility.h"
#include "singularis/planners/AtlasGBF.h"
#include "singularis/planners/HexapodPlanning.h"
#include "singularis/plugins/PluginRegistry.h"

using namespace singularis;

namespace
{
    /** The first failure of the re-check of a path, empty when it passes. */
    std::string verify(const planners::HexapodPlanningProblem &p, const std::vector<Eigen::VectorXd> &states)
    {
        const int k = static_cast<int>(p.pose.parameterNames.size());
        int sign = 0;
        for (std::size_t i = 0; i < states.size(); ++i)
        {
            const Eigen::VectorXd &x = states[i];
            const mechanisms::Vector6d pose = x.head<6>();
            const mechanisms::WrenchFeasibilityCheck c = mechanisms::checkWrenchFeasibility(p.file.hexapod, pose, 500);
            const std::string where = "state " + std::to_string(i) + ": ";
            if (!c.lengthsInside)
                return where + "a leg length is out of its limits";
            if (!c.forcesInside)
                return where + "a sampled wrench needs forces out of their limits";
            const int s = c.detJ > 0.0 ? 1 : -1;
            if (sign != 0 && s != sign)
                return where + "det J changed sign";
            sign = s;
            for (const auto &[index, value] : p.pose.fixed)
                if (std::abs(x[index] - value) > 1e-6)
                    return where + "a fixed pose coordinate moved";
            Eigen::VectorXd u(6 + k);
            u << pose, x.segment(state_spaces::WrenchFeasibleConstraint::kOmega, k);
            for (const auto &e : p.pose.equations)
                if (std::abs(e.evaluate(u.data())) > 1e-6)
                    return where + "off the pose equations";
            if (i > 0 && (x - states[i - 1]).norm() > 2.0 * p.delta)
                return where + "a jump from the previous state";
        }
        return {};
    }

    class HexapodModel : public ::testing::TestWithParam<const char *>
    {
    };
}

TEST_P(HexapodModel, PlansAndEveryStateIsWrenchFeasible)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const planners::HexapodPlanningProblem p =
        planners::loadHexapodPlanningProblem(std::string(SINGULARIS_MODELS_DIR) + "/" + GetParam() + ".yaml");
    planners::HexapodPlanningContext c = planners::makeHexapodPlanningContext(p, planners::ConstrainedSpaceType::Projected);
    const plugins::PluginRegistry registry = plugins::builtinPlugins();
    ASSERT_TRUE(registry.planners().has(p.planner)) << p.planner;
    const ompl::base::PlannerPtr planner = registry.planners().get(p.planner)(c.setup->getSpaceInformation());
    planners::configureHexapodPlanner(*planner, p);
    c.setup->setPlanner(planner);
    // The atlas, not the clock, bounds these runs (a sanitizer build runs about ten times slower).
    const ompl::base::PlannerStatus status = c.setup->solve(std::max(p.timeLimit, 600.0));
    ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION) << status.asString();
    std::vector<Eigen::VectorXd> states;
    for (const auto *s : c.setup->getSolutionPath().getStates())
        states.emplace_back(*s->as<ompl::base::ConstrainedStateSpace::StateType>());
    ASSERT_GE(states.size(), 2u);
    EXPECT_EQ(verify(p, states), "");
    EXPECT_LT((states.front().head<6>() - p.start.head<6>()).norm(), 1e-6);
    EXPECT_LT((states.back().head<6>() - p.goal.head<6>()).norm(), 1e-6);
    ::testing::Test::RecordProperty("seconds", std::to_string(c.setup->getLastPlanComputationTime()));
    ::testing::Test::RecordProperty("states", std::to_string(states.size()));
}

INSTANTIATE_TEST_SUITE_P(Table61, HexapodModel,
                         ::testing::Values("robocrane-rotation", "robocrane-rotation-theta0", "robocrane-rotation-theta0b",
                                           "hexacrane-sphere-q1q2", "hexacrane-sphere-torsion", "hexacrane-unconstrained",
                                           "li-gough-stewart-plane",
                                           "li-gough-stewart-space", "inria-left-hand"),
                         [](const ::testing::TestParamInfo<const char *> &info) {
                             std::string name = info.param;
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

TEST(RoboCraneRotation, TheStartsOnThetaZeroAreOneOrientation)  // Sect. 6.4.1
{
    const auto load = [](const std::string &name) {
        return planners::loadHexapodPlanningProblem(std::string(SINGULARIS_MODELS_DIR) + "/" + name + ".yaml");
    };
    const planners::HexapodPlanningProblem a = load("robocrane-rotation-theta0"), b = load("robocrane-rotation-theta0b");
    EXPECT_NE(a.start[3], b.start[3]);
    const Eigen::Matrix3d Ra = mechanisms::tiltTorsion(a.start[3], a.start[4], a.start[5]);
    const Eigen::Matrix3d Rb = mechanisms::tiltTorsion(b.start[3], b.start[4], b.start[5]);
    EXPECT_LT((Ra - Rb).norm(), 1e-12);
}

TEST(HexapodAtlas, TwoThreadsCuttingDomainsBuildTheSameAtlasAndPath)
{
    // The INRIA hand's 6-D GBF with small charts (r = 2, the file has 10): its chart domains have
    // hundreds of neighbours of about a thousand vertices each, so the neighbours' cuts are shared
    // (Atlas::cutDomains).
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    planners::HexapodPlanningProblem p =
        planners::loadHexapodPlanningProblem(std::string(SINGULARIS_MODELS_DIR) + "/inria-left-hand.yaml");
    ASSERT_EQ(p.planner, "atlas_gbf");
    p.radius = 2.0;
    p.epsilon = 1.0;
    struct Run
    {
        std::vector<Eigen::VectorXd> states, centres;
        std::vector<std::vector<int>> neighbours;
        std::size_t shared = 0;
    };
    const auto run = [&p](unsigned threads) {
        planners::HexapodPlanningContext c = planners::makeHexapodPlanningContext(p, planners::ConstrainedSpaceType::Projected);
        auto planner = std::make_shared<planners::AtlasGBF>(c.setup->getSpaceInformation());
        planners::configureHexapodPlanner(*planner, p);
        planner->setThreads(threads);
        c.setup->setPlanner(planner);
        Run r;
        EXPECT_EQ(c.setup->solve(600.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        for (const auto *s : c.setup->getSolutionPath().getStates())
            r.states.emplace_back(*s->as<ompl::base::ConstrainedStateSpace::StateType>());
        const planners::Atlas &atlas = *planner->atlas();
        for (std::size_t i = 0; i < atlas.chartCount(); ++i)
        {
            r.centres.push_back(atlas.chart(static_cast<int>(i)).centre());
            r.neighbours.push_back(atlas.chart(static_cast<int>(i)).neighbours());
        }
        r.shared = atlas.sharedCutCount();
        return r;
    };
    const Run one = run(1), two = run(2);
    EXPECT_EQ(one.shared, 0u);
    EXPECT_GT(two.shared, 10u);
    ASSERT_EQ(one.centres.size(), two.centres.size());
    for (std::size_t i = 0; i < one.centres.size(); ++i)
    {
        ASSERT_EQ(one.centres[i], two.centres[i]) << "chart " << i;  // to the bit
        ASSERT_EQ(one.neighbours[i], two.neighbours[i]) << "chart " << i;
    }
    ASSERT_EQ(one.states.size(), two.states.size());
    for (std::size_t i = 0; i < one.states.size(); ++i)
        EXPECT_EQ(one.states[i], two.states[i]) << "state " << i;
    EXPECT_EQ(verify(p, two.states), "");
}
