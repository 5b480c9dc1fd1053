// OMPL's RRTConnect on the plain C-space with a forward singularity set as an obstacle (issue 7):
// the sinusoid (Sect. 5.4), whose set sinusoid-singularity-boxes.yaml computes on demand with
// branch-and-prune, and the 3-RRR's constant-orientation slice, whose set (tens of minutes of
// branch-and-prune) three-rrr-singularity-boxes.yaml reads from a saved boxes.json. Every densified
// path state is outside the boxes, so det L_y keeps its sign, while a path planned without them
// crosses det L_y = 0.
#include <cmath>

#include <gtest/gtest.h>

#include <ompl/base/spaces/constraint/ConstrainedStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "../mechanisms/TestModels.h"
#include "singularis/mechanisms/SingularitySystem.h"
#include "singularis/plugins/ValidityCheckers.h"
#include "singularis/state_spaces/BoxSetFile.h"
#include "singularis/state_spaces/BoxSetValidityChecker.h"
#include "singularis/state_spaces/CSpaceConstraint.h"

using namespace singularis;

namespace
{
    struct PathCount
    {
        int checked = 0;
        int inside = 0;     ///< densified states inside a box (linear scan)
        int otherSign = 0;  ///< densified states where det L_y has not the start's sign
    };

    /** Plans with RRTConnect and counts, at points 0.005 apart along the path (projected onto C by
        an independent CSpaceConstraint), those inside a box inflated by `margin` and those past
        det L_y = 0. */
    PathCount planAndCount(const planners::PlanningProblem &problem, planners::PlanningContext &context,
                           const solver::BoxSet &boxes, double margin)
    {
        PathCount r;
        auto planner = std::make_shared<ompl::geometric::RRTConnect>(context.setup->getSpaceInformation());
        planners::configurePlanner(*planner, problem, context);
        context.setup->setPlanner(planner);
        // RRTConnect stops at its first solution (about a second in a Release build); the limit
        // leaves room for sanitizer builds.
        EXPECT_EQ(context.setup->solve(120.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        ompl::geometric::PathGeometric path = context.setup->getSolutionPath();
        path.interpolate();
        const state_spaces::CSpaceConstraint cspace(problem.file.formulation, planners::fixedEquations(problem),
                                                    state_spaces::Avoid::Forward, false);
        const int nq = cspace.configurationDimension();
        auto insideSomeBox = [&](const Eigen::VectorXd &q) {
            for (const solver::SolutionBox &b : boxes.boxes)
            {
                bool in = true;
                for (int i = 0; i < nq && in; ++i)
                    in = q[i] >= b.box[i].lo - margin && q[i] <= b.box[i].hi + margin;
                if (in)
                    return true;
            }
            return false;
        };
        const double sign = cspace.determinant(problem.startConfiguration) > 0 ? 1.0 : -1.0;
        for (std::size_t k = 0; k + 1 < path.getStateCount(); ++k)
        {
            const Eigen::VectorXd a =
                context.constraint->configuration(*path.getState(k)->as<ompl::base::ConstrainedStateSpace::StateType>());
            const Eigen::VectorXd b =
                context.constraint->configuration(*path.getState(k + 1)->as<ompl::base::ConstrainedStateSpace::StateType>());
            const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.005)));
            for (int i = 0; i <= n; ++i)
            {
                Eigen::VectorXd q = a + (b - a) * (static_cast<double>(i) / n);
                EXPECT_TRUE(cspace.project(q));
                r.inside += insideSomeBox(q);
                r.otherSign += cspace.determinant(q) * sign <= 0.0;
                ++r.checked;
            }
        }
        return r;
    }
}

TEST(SingularityBoxesPlanning, RRTConnectOnTheCSpaceStaysOutsideTheForwardSingularityBoxes)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(5);
    const planners::PlanningProblem problem = planners::loadPlanningProblem(test::modelPath("sinusoid-singularity-boxes"));
    ASSERT_FALSE(problem.avoid.has_value());
    const plugins::PluginRegistry registry = plugins::builtinPlugins();
    // The same set, computed here: the boxes the checker must keep the path out of.
    solver::BranchAndPruneOptions options;
    options.sigma = 0.1;
    const solver::BoxSet boxes = solver::branchAndPrune(
        mechanisms::buildSingularitySystem(*problem.file.formulation, mechanisms::SingularitySet::Forward).system, options);
    ASSERT_TRUE(boxes.stats.complete);
    ASSERT_GT(boxes.boxes.size(), 10u);

    planners::PlanningContext context = planners::makePlanningContext(problem, planners::ConstrainedSpaceType::Projected);
    plugins::installValidityCheckers(context, problem, registry);
    const auto *checker = dynamic_cast<const state_spaces::AllValidityChecker *>(context.setup->getStateValidityChecker().get());
    ASSERT_NE(checker, nullptr);
    ASSERT_EQ(checker->parts().size(), 2u);
    EXPECT_EQ(checker->parts()[1].first, "singularity_boxes");
    const auto *boxChecker = dynamic_cast<const state_spaces::BoxSetValidityChecker *>(checker->parts()[1].second.get());
    ASSERT_NE(boxChecker, nullptr);
    EXPECT_EQ(boxChecker->boxCount(), boxes.boxes.size());

    const PathCount avoiding = planAndCount(problem, context, boxes, 0.05);
    EXPECT_GT(avoiding.checked, 100);
    EXPECT_EQ(avoiding.inside, 0);
    EXPECT_EQ(avoiding.otherSign, 0);  // outside a complete enclosure of det L_y = 0 the sign cannot change

    // The same query with the domain checker alone runs into the boxes and across the locus.
    planners::PlanningContext plain = planners::makePlanningContext(problem, planners::ConstrainedSpaceType::Projected);
    const PathCount crossing = planAndCount(problem, plain, boxes, 0.05);
    EXPECT_GT(crossing.inside, 0);
    EXPECT_GT(crossing.otherSign, 0);
}

TEST(SingularityBoxesPlanning, RRTConnectOnTheThreeRrrSliceStaysOutsideTheSavedForwardSingularityBoxes)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(5);
    const planners::PlanningProblem problem = planners::loadPlanningProblem(test::modelPath("three-rrr-singularity-boxes"));
    ASSERT_FALSE(problem.avoid.has_value());
    const state_spaces::BoxSetFile saved =
        state_spaces::readBoxSetFile(std::string(SINGULARIS_MODELS_DIR) + "/three-rrr-plan-forward.boxes.json");
    ASSERT_EQ(saved.set, "forward");
    ASSERT_GT(saved.boxes.boxes.size(), 100u);
    EXPECT_TRUE(saved.boxes.stats.complete);

    const plugins::PluginRegistry registry = plugins::builtinPlugins();
    planners::PlanningContext context = planners::makePlanningContext(problem, planners::ConstrainedSpaceType::Projected);
    plugins::installValidityCheckers(context, problem, registry);
    const auto *checker = dynamic_cast<const state_spaces::AllValidityChecker *>(context.setup->getStateValidityChecker().get());
    ASSERT_NE(checker, nullptr);
    ASSERT_EQ(checker->parts().size(), 2u);
    const auto *boxChecker = dynamic_cast<const state_spaces::BoxSetValidityChecker *>(checker->parts()[1].second.get());
    ASSERT_NE(boxChecker, nullptr);
    EXPECT_EQ(boxChecker->boxCount(), saved.boxes.boxes.size());

    const PathCount avoiding = planAndCount(problem, context, saved.boxes, 0.001);
    EXPECT_GT(avoiding.checked, 100);
    EXPECT_EQ(avoiding.inside, 0);
    EXPECT_EQ(avoiding.otherSign, 0);

    // Without the boxes RRTConnect's path runs through the forward singularity locus.
    planners::PlanningContext plain = planners::makePlanningContext(problem, planners::ConstrainedSpaceType::Projected);
    const PathCount crossing = planAndCount(problem, plain, saved.boxes, 0.001);
    EXPECT_GT(crossing.inside, 0);
    EXPECT_GT(crossing.otherSign, 0);
}
