#include <gtest/gtest.h>

#include <ompl/base/ConstrainedSpaceInformation.h>

#include "singularis/benchmarking/Experiment.h"
#include "singularis/benchmarking/PathVerification.h"
#include "singularis/state_spaces/VelocityDeterminant.h"

using namespace singularis;

namespace
{
    /** The dense path atlas_astar finds on the sinusoid of Sect. 5.4. */
    struct SolvedSinusoid
    {
        benchmarking::Experiment experiment;
        std::vector<Eigen::VectorXd> states;
    };

    SolvedSinusoid solve()
    {
        const auto registry = plugins::builtinPlugins();
        const auto problem = std::make_shared<const planners::PlanningProblem>(
            planners::loadPlanningProblem(std::string(SINGULARIS_MODELS_DIR) + "/sinusoid-plan.yaml"));
        SolvedSinusoid s{benchmarking::makeExperiment("sinusoid@projected", problem, "projected", registry), {}};
        benchmarking::addPlanner(s.experiment, registry, "atlas_astar");
        auto &setup = *s.experiment.context.setup;
        setup.setPlanner(s.experiment.planners[0]);
        EXPECT_EQ(setup.solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        for (const ompl::base::State *x : setup.getSolutionPath().getStates())
            s.states.emplace_back(*x->as<ompl::base::ConstrainedStateSpace::StateType>());
        return s;
    }
}

TEST(PathVerification, AcceptsTheAtlasPathAndMeasuresItsClearance)
{
    const SolvedSinusoid s = solve();
    const auto &e = s.experiment;
    const auto check = benchmarking::verifyPath(*e.problem, e.context, s.states, 1e-6);
    EXPECT_TRUE(check.verified);
    EXPECT_LT(check.residualMax, 1e-8);
    EXPECT_LE(check.maxStep, 2.0 * e.problem->delta);
    // det L_y = ∂Φ/∂q3 for inputs q1, q2: recomputed here from Φ = q1 − α cos(β(q2² + q3²)).
    double least = INFINITY;
    for (const auto &x : s.states)
        least = std::min(least, std::abs(0.5 * std::sin(0.25 * (x[1] * x[1] + x[2] * x[2])) * 0.25 * 2.0 * x[2]));
    EXPECT_NEAR(check.minAbsDetLy, least, 1e-9);
    EXPECT_GE(check.minAbsDetLy, 1.0 / e.problem->bMax);
}

TEST(PathVerification, RejectsPerturbedSparseAndMisplacedPaths)
{
    const SolvedSinusoid s = solve();
    const auto &e = s.experiment;
    ASSERT_GT(s.states.size(), 10u);

    auto perturbed = s.states;
    perturbed[perturbed.size() / 2][1] += 0.01;  // off the manifold
    const auto off = benchmarking::verifyPath(*e.problem, e.context, perturbed, 1e-6);
    EXPECT_FALSE(off.verified);
    EXPECT_GT(off.residualMax, 1e-4);

    std::vector<Eigen::VectorXd> sparse;
    for (std::size_t k = 0; k < s.states.size(); k += 20)
        sparse.push_back(s.states[k]);
    sparse.push_back(s.states.back());
    EXPECT_FALSE(benchmarking::verifyPath(*e.problem, e.context, sparse, 1e-6).verified);

    const std::vector<Eigen::VectorXd> reversed(s.states.rbegin(), s.states.rend());
    EXPECT_FALSE(benchmarking::verifyPath(*e.problem, e.context, reversed, 1e-6).verified);
    EXPECT_FALSE(benchmarking::verifyPath(*e.problem, e.context, {}, 1e-6).verified);
}
