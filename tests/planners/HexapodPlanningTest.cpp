// Wrench-feasible planning on the IRI Hexacrane sphere task (book Sect. 6.4.2). Every path is
// re-checked independently of the planner's equations: leg lengths, 500 wrenches of the
// ellipsoid's surface solved by J f = w (mechanisms::checkWrenchFeasibility), the sign of det J.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include <Eigen/LU>
#include <ompl/base/spaces/constraint/ConstrainedStateSpace.h>
#include <ompl/util/Console.h>

#include "singularis/mechanisms/WrenchFeasibility.h"
#include "singularis/planners/AtlasAStar.h"
#include "singularis/planners/AtlasGBF.h"
#include "singularis/planners/HexapodCosts.h"
#include "singularis/planners/HexapodPlanning.h"

using namespace singularis;
using planners::HexapodPlanningProblem;

namespace
{
    const std::string kProblem = std::string(SINGULARIS_MODELS_DIR) + "/hexacrane-sphere.yaml";

    mechanisms::Vector6d spherePose(double w1, double w2)
    {
        mechanisms::Vector6d u;
        u << 130 * std::cos(w1) * std::sin(w2), 130 * std::sin(w1) * std::sin(w2), 306 + 130 * std::cos(w2), w1, w2, 0;
        return u;
    }

    struct Plan
    {
        ompl::base::PlannerStatus status;
        std::vector<Eigen::VectorXd> states;
        std::size_t charts = 0;
        double seconds = 0.0;
        bool noPath = false;
    };

    Plan plan(const HexapodPlanningProblem &problem, bool greedy)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        planners::HexapodPlanningContext c = planners::makeHexapodPlanningContext(problem, planners::ConstrainedSpaceType::Projected);
        const auto si = c.setup->getSpaceInformation();
        std::shared_ptr<planners::AtlasPlanner> planner;
        if (greedy)
            planner = std::make_shared<planners::AtlasGBF>(si);
        else
            planner = std::make_shared<planners::AtlasAStar>(si);
        planners::configureHexapodPlanner(*planner, problem);
        c.setup->setPlanner(planner);
        Plan p;
        // The atlas, not the clock, bounds these runs: the file's time limit suits a Release
        // build, a sanitizer build runs about ten times slower.
        p.status = c.setup->solve(std::max(problem.timeLimit, 300.0));
        p.seconds = c.setup->getLastPlanComputationTime();
        p.charts = planner->atlas() ? planner->atlas()->chartCount() : 0;
        p.noPath = planner->noPathProved();
        if (p.status == ompl::base::PlannerStatus::EXACT_SOLUTION)
            for (const auto *s : c.setup->getSolutionPath().getStates())
                p.states.emplace_back(*s->as<ompl::base::ConstrainedStateSpace::StateType>());
        return p;
    }

    /** The independent re-check of a path; a message on the first failure, empty when it passes. */
    std::string verify(const HexapodPlanningProblem &problem, const std::vector<Eigen::VectorXd> &states)
    {
        int sign = 0;
        for (std::size_t k = 0; k < states.size(); ++k)
        {
            const Eigen::VectorXd &x = states[k];
            const mechanisms::Vector6d u = x.head<6>();
            const mechanisms::WrenchFeasibilityCheck c = mechanisms::checkWrenchFeasibility(problem.file.hexapod, u, 500);
            std::ostringstream where;
            where << "state " << k << " (w1 = " << x[90] << ", w2 = " << x[91] << "): ";
            if (!c.lengthsInside)
                return where.str() + "a leg length is out of its limits";
            if (!c.forcesInside)
                return where.str() + "a sampled wrench needs forces out of their limits";
            const int s = c.detJ > 0.0 ? 1 : -1;
            if (sign != 0 && s != sign)
                return where.str() + "det J changed sign";
            sign = s;
            // Still on the sphere task (6.19).
            if ((u - spherePose(x[90], x[91])).lpNorm<Eigen::Infinity>() > 1e-6)
                return where.str() + "off the sphere task";
            if (k > 0 && (x - states[k - 1]).norm() > 2.0 * problem.delta)
                return where.str() + "a jump from the previous state";
        }
        return {};
    }
}

TEST(HexacraneSphere, StraightInterpolationFromQ2ToQ3LeavesTheWrenchFeasibleSet)  // Sect. 6.4.2
{
    const HexapodPlanningProblem p = planners::loadHexapodPlanningProblem(kProblem);
    EXPECT_NEAR((p.start.head<6>() - spherePose(0.55, 0.75)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((p.goal.head<6>() - spherePose(2.63, 0.75)).norm(), 0.0, 1e-9);
    int firstViolated = -1;
    for (int k = 0; k <= 100 && firstViolated < 0; ++k)
    {
        const Eigen::VectorXd w = p.start.tail(2) + (p.goal.tail(2) - p.start.tail(2)) * (k / 100.0);
        if (!mechanisms::checkWrenchFeasibility(p.file.hexapod, spherePose(w[0], w[1]), 500).feasible())
            firstViolated = k;
    }
    ASSERT_GE(firstViolated, 0) << "the straight interpolation stayed feasible";
    const double w1 = 0.55 + (2.63 - 0.55) * firstViolated / 100.0;
    const mechanisms::WrenchFeasibilityCheck c = mechanisms::checkWrenchFeasibility(p.file.hexapod, spherePose(w1, 0.75), 500);
    EXPECT_TRUE(c.lengthsInside);
    EXPECT_FALSE(c.forcesInside);  // a cable goes slack (or over-tense) at w1 ≈ 1.7
    ::testing::Test::RecordProperty("first_violated_w1", std::to_string(w1));
    ::testing::Test::RecordProperty("violated_min_force_margin", std::to_string(c.minForceMargin));
}

TEST(HexacraneSphere, PlannedPathFromQ2ToQ3StaysWrenchFeasible)
{
    const HexapodPlanningProblem p = planners::loadHexapodPlanningProblem(kProblem);
    for (const bool greedy : {false, true})
    {
        const Plan result = plan(p, greedy);
        ASSERT_EQ(result.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << (greedy ? "GBF" : "A*");
        EXPECT_EQ(verify(p, result.states), "") << (greedy ? "GBF" : "A*");
        EXPECT_NEAR((result.states.front().head<6>() - spherePose(0.55, 0.75)).norm(), 0.0, 1e-6);
        EXPECT_NEAR((result.states.back().head<6>() - spherePose(2.63, 0.75)).norm(), 0.0, 1e-6);
        // The detour: the path tilts further, away from the latitude the straight line keeps.
        double highestTilt = 0.0;
        for (const auto &x : result.states)
            highestTilt = std::max(highestTilt, x[91]);
        EXPECT_GT(highestTilt, 0.85);
        const std::string tag = greedy ? "gbf_" : "astar_";
        ::testing::Test::RecordProperty(tag + "seconds", std::to_string(result.seconds));
        ::testing::Test::RecordProperty(tag + "charts", std::to_string(result.charts));
        ::testing::Test::RecordProperty(tag + "states", std::to_string(result.states.size()));
    }
}

TEST(HexacraneSphere, PlansQ1ToQ2ToQ3)
{
    HexapodPlanningProblem p = planners::loadHexapodPlanningProblem(kProblem);
    const Eigen::VectorXd q1 = (Eigen::VectorXd(8) << spherePose(0.55, M_PI / 2), 0.55, M_PI / 2).finished();
    const Eigen::VectorXd q2 = p.start, q3 = p.goal;
    for (const auto &[from, to] : {std::make_pair(q1, q2), std::make_pair(q2, q3)})
    {
        p.start = from;
        p.goal = to;
        const Plan result = plan(p, true);  // GBF: A* needs about 15 s for q1 -> q2 here
        ::testing::Test::RecordProperty(std::string(from == q1 ? "q1q2" : "q2q3") + "_gbf_seconds",
                                        std::to_string(result.seconds));
        ASSERT_EQ(result.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << result.status.asString() << " no path "
                                                                            << result.noPath << " charts " << result.charts;
        EXPECT_EQ(verify(p, result.states), "");
        EXPECT_NEAR((result.states.back().head<6>() - to.head<6>()).norm(), 0.0, 1e-6);
    }
}

TEST(HexacraneContact, PlannedPathBalancesTheWeightPlusTheContactWrench)  // Sect. 6.5
{
    const HexapodPlanningProblem p =
        planners::loadHexapodPlanningProblem(std::string(SINGULARIS_TEST_DATA_DIR) + "/hexacrane-contact.yaml");
    const Plan result = plan(p, true);
    ASSERT_EQ(result.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << result.charts << " charts";
    EXPECT_EQ(verify(p, result.states), "");  // against the bound, the ellipsoid of radius 0.03
    // Independently of the bound: sums of a point of ∂K_w (ball of radius 0.01 about the weight) and
    // one of ∂K_c (radius sqrt(1e-5) about w_c), about G = P with F1 axes, taken to F1 by (6.21)
    // and balanced by J f = w with f strictly inside (0.1, 6.58) N.
    mechanisms::Vector6d ww, wc;
    ww << 0, 0, -0.6 * 9.81, 0, 0, 0;
    wc << 0, 0, -0.5, 0, 0, 0;
    std::mt19937 random(3);
    std::normal_distribution<double> normal;
    auto unit = [&] {
        mechanisms::Vector6d z;
        for (int i = 0; i < 6; ++i)
            z[i] = normal(random);
        return mechanisms::Vector6d(z.normalized());
    };
    double fMin = 1e300, fMax = -1e300, fMinWeightOnly = 1e300;
    for (std::size_t k = 0; k < result.states.size(); k += 5)
    {
        const mechanisms::Vector6d u = result.states[k].head<6>();
        const Eigen::PartialPivLU<mechanisms::Matrix6d> lu(p.file.hexapod.jacobian(u));
        const mechanisms::Matrix6d e = mechanisms::wrenchTransform(Eigen::Matrix3d::Identity(), u.head<3>());
        for (int sample = 0; sample < 200; ++sample)
        {
            const mechanisms::Vector6d f = lu.solve(e * (ww + 0.01 * unit() + wc + std::sqrt(1e-5) * unit()));
            fMin = std::min(fMin, f.minCoeff());
            fMax = std::max(fMax, f.maxCoeff());
        }
        fMinWeightOnly = std::min(fMinWeightOnly, lu.solve(e * ww).minCoeff());
    }
    EXPECT_GT(fMin, 0.1);
    EXPECT_LT(fMax, 6.58);
    ::testing::Test::RecordProperty("charts", std::to_string(result.charts));
    ::testing::Test::RecordProperty("states", std::to_string(result.states.size()));
    ::testing::Test::RecordProperty("force_range", std::to_string(fMin) + " " + std::to_string(fMax));
    ::testing::Test::RecordProperty("min_force_weight_only", std::to_string(fMinWeightOnly));
}

TEST(HexacraneTorsion, ThePathCrossesSigmaEqualsPiToTheGoalsNearestImage)  // Sect. 6.4: angles modulo 2π
{
    const std::string file = std::string(SINGULARIS_TEST_DATA_DIR) + "/hexacrane-torsion.yaml";
    HexapodPlanningProblem p = planners::loadHexapodPlanningProblem(file);
    // σ_g = −3.0 is taken as its image −3.0 + 2π = 3.2832, within π of σ_s = 3.0, in the default
    // window [σ_s − π, σ_s + π].
    EXPECT_NEAR(p.goal[5], 2.0 * M_PI - 3.0, 1e-12);
    EXPECT_NEAR(p.domain.pose[5].lo, 3.0 - M_PI, 1e-12);
    EXPECT_NEAR(p.domain.pose[5].hi, 3.0 + M_PI, 1e-12);
    const Plan result = plan(p, false);
    ASSERT_EQ(result.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << result.charts << " charts";
    double highest = -1e300;
    for (std::size_t k = 0; k < result.states.size(); ++k)
    {
        const mechanisms::Vector6d u = result.states[k].head<6>();
        EXPECT_TRUE(mechanisms::checkWrenchFeasibility(p.file.hexapod, u, 500).feasible()) << k;
        if (k > 0)
        {
            EXPECT_LT((result.states[k] - result.states[k - 1]).norm(), 2.0 * p.delta) << k;
        }
        highest = std::max(highest, u[5]);
    }
    EXPECT_GT(highest, M_PI);  // across the seam, not back through σ = 0
    EXPECT_NEAR(result.states.back()[5], 2.0 * M_PI - 3.0, 1e-6);
    // The same orientation: R(σ_g) = R(σ_g + 2π).
    EXPECT_NEAR((mechanisms::tiltTorsion(0, 0, result.states.back()[5]) - mechanisms::tiltTorsion(0, 0, -3.0)).norm(), 0.0,
                1e-6);
    ::testing::Test::RecordProperty("charts", std::to_string(result.charts));
    ::testing::Test::RecordProperty("states", std::to_string(result.states.size()));

    // Cut at ±π (the former behaviour, as an explicit domain): the goal keeps σ = −3.0 and the
    // atlas closes without reaching it.
    p.domain.pose[5] = {-3.14159, 3.14159};
    p.goal[5] = -3.0;
    const Plan cut = plan(p, false);
    EXPECT_EQ(cut.status, ompl::base::PlannerStatus::ABORT);
    EXPECT_TRUE(cut.noPath);
    ::testing::Test::RecordProperty("cut_charts", std::to_string(cut.charts));
}

TEST(HexacraneSphere, DisconnectedFeasibleComponentsGiveNoPath)
{
    // In the band w2 in [0.68, 0.82] the platform cannot cross the azimuths between q2 and q3
    // (the straight line's gap): with the task restricted to it, q2 and q3 lie in different
    // components of the wrench-feasible set and the atlas closes without reaching q3.
    HexapodPlanningProblem p = planners::loadHexapodPlanningProblem(kProblem);
    p.pose.parameterRanges[1] = {0.68, 0.82};
    const Plan result = plan(p, false);
    EXPECT_EQ(result.status, ompl::base::PlannerStatus::ABORT);
    EXPECT_TRUE(result.noPath);
    ::testing::Test::RecordProperty("charts", std::to_string(result.charts));
    ::testing::Test::RecordProperty("seconds", std::to_string(result.seconds));
}

TEST(HexapodCosts, ArcAndGeodesicAgreeWithClosedForms)
{
    const auto arc = planners::sphereArcCost(Eigen::Vector3d(0, 0, 306), 130);
    Eigen::VectorXd a = Eigen::VectorXd::Zero(92), b = a;
    a.head<6>() = spherePose(0.55, 0.75);
    b.head<6>() = spherePose(2.63, 0.75);
    // Two points on the latitude w2: the great-circle angle from cos = n_a·n_b.
    const double cosine = std::sin(0.75) * std::sin(0.75) * std::cos(2.63 - 0.55) + std::cos(0.75) * std::cos(0.75);
    EXPECT_NEAR(arc(a, b), 130 * std::acos(cosine), 1e-9);
    // Pure tilts by w2 about axes at azimuths w1 (σ = 0): the rotation between R(0.55, 0.75, 0) and
    // R(0.55, 0.25, 0) is a tilt of 0.5 about one axis.
    b.head<6>() = spherePose(0.55, 0.25);
    EXPECT_NEAR(planners::so3GeodesicCost(a, b), 0.5, 1e-12);
}
