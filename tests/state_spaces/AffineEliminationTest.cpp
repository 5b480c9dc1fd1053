#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "../planners/PlanningTestUtils.h"
#include "singularis/planners/AtlasAStar.h"
#include "singularis/planners/PlanningContext.h"
#include "singularis/planners/PlanningProblem.h"
#include "singularis/state_spaces/AffineElimination.h"
#include "singularis/state_spaces/CSpaceConstraint.h"
#include "singularis/state_spaces/SingularityFreeConstraint.h"

using namespace singularis;

namespace
{
    solver::Expression q(int i)
    {
        return solver::Expression::variable(i);
    }

    /** Max relative deviation of c's Jacobian from central differences at x. */
    double jacobianError(const state_spaces::MechanismConstraint &c, const Eigen::VectorXd &x)
    {
        const int n = static_cast<int>(c.getAmbientDimension()), k = static_cast<int>(c.getCoDimension());
        Eigen::MatrixXd J(k, n);
        c.jacobian(x, J);
        const Eigen::MatrixXd N = test::numericalJacobian(c, x);
        return (J - N).lpNorm<Eigen::Infinity>() / std::max(1.0, N.lpNorm<Eigen::Infinity>());
    }

    mechanisms::MechanismFile threeRpr()
    {
        return mechanisms::loadMechanismFile(std::string(SINGULARIS_MODELS_DIR) + "/../../benchmarks/planning/three-rpr-cuik.yaml");
    }
}

TEST(AffineElimination, TakesOutFixedVariablesAndUnitAliasesInOrderAndResolvesChains)  // CuikSuite level 2
{
    const std::vector<solver::Expression> equations = {
        q(0) - q(1),                     // q1 = q0 (both unit: the higher index goes)
        q(2) + 2.0 * q(3) - 1.0,         // q2 = 1 − 2 q3
        3.0 * q(4) - 6.0,                // q4 = 2
        q(1) - q(5),                     // read as q0 − q5: q5 = q0 (a chain through q1)
        q(0) * q(0) + q(5) * q(5) - 1.0,  // not affine: kept
        2.0 * q(6) + 3.0 * q(7) - 1.0,   // no unit coefficient: kept
        q(4) - 2.0,                      // read as 0 = 0: kept (redundant, no variable left)
    };
    const state_spaces::AffineElimination e(equations, 8, true);
    EXPECT_EQ(e.keptVariables(), (std::vector<int>{0, 3, 6, 7}));
    EXPECT_EQ(e.eliminatedEquations(), (std::vector<int>{0, 1, 2, 3}));
    EXPECT_EQ(e.keptEquations(), (std::vector<int>{4, 5, 6}));
    EXPECT_EQ(e.substitution(5).coordinate, 0);
    EXPECT_DOUBLE_EQ(e.substitution(2).factor, -2.0);
    EXPECT_EQ(e.substitution(4).coordinate, -1);
    EXPECT_DOUBLE_EQ(e.substitution(4).offset, 2.0);

    // Every eliminated equation holds at every expanded point; restrict inverts expand.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    for (int trial = 0; trial < 20; ++trial)
    {
        Eigen::VectorXd x(4), full(8), back(4);
        for (int i = 0; i < 4; ++i)
            x[i] = u(rng);
        e.expand(x.data(), full.data());
        for (int row : e.eliminatedEquations())
            EXPECT_NEAR(equations[row].evaluate(full), 0.0, 1e-12) << "equation " << row;
        e.restrict(full.data(), back.data());
        EXPECT_EQ(back, x);
    }

    const state_spaces::AffineElimination none(equations, 8, false);
    EXPECT_EQ(none.coordinates(), 8);
    EXPECT_EQ(none.keptEquations().size(), equations.size());
}

TEST(AffineElimination, TheCuikSuitesThreeRprLosesItsAliasesAndKeepsItsManifold)  // examples/SingFree/3RPR.cuik
{
    const mechanisms::MechanismFile rpr = threeRpr();
    const Eigen::VectorXd q = test::configuration(rpr, {{"L2", 15.38}, {"L3", 12.0}});
    const state_spaces::SingularityFreeConstraint simplified(rpr.formulation, 3.125e-6);
    const state_spaces::SingularityFreeConstraint plain(rpr.formulation, 3.125e-6, state_spaces::Avoid::Forward, {}, false);
    // q1 = p (the leg vector of the constant leg) and w = (−u_y, u_x) go: 10 + b of 14 + b.
    EXPECT_EQ(simplified.getAmbientDimension(), 11u);
    EXPECT_EQ(plain.getAmbientDimension(), 15u);
    EXPECT_EQ(simplified.getManifoldDimension(), plain.getManifoldDimension());
    const auto names = rpr.formulation->system().variableNames();
    for (int v : simplified.elimination().keptVariables())
        EXPECT_TRUE(names[v] != "q1x" && names[v] != "q1y" && names[v] != "wx" && names[v] != "wy") << names[v];

    const Eigen::VectorXd x = simplified.lift(q);
    EXPECT_LT((simplified.configuration(x) - q).lpNorm<Eigen::Infinity>(), 1e-12);
    EXPECT_LT(simplified.residual(x), 1e-9);
    EXPECT_NEAR(simplified.determinant(q), plain.determinant(q), 1e-9 * std::abs(plain.determinant(q)));
    EXPECT_LT(jacobianError(simplified, x), 1e-6);
    // Off C, residual() is the unsimplified residual of the expanded configuration.
    Eigen::VectorXd y = x;
    y[0] += 0.01;
    EXPECT_LT(jacobianError(simplified, y), 1e-6);
    EXPECT_NEAR(simplified.residual(y), plain.residual(plain.lift(simplified.configuration(y))), 1e-12);

    // The domain includes the eliminated variables' ranges (|q1x| ≤ 15 while |px| ≤ 100).
    Eigen::VectorXd far = x;
    far[simplified.elimination().substitution(rpr.formulation->system().variableIndex("q1x")).coordinate] = 20.0;
    EXPECT_FALSE(simplified.inDomain(far));
    EXPECT_TRUE(simplified.inDomain(x));
}

TEST(AffineElimination, ThreeRprAssemblyModeChangeIsSolvedWithAndWithoutSimplification)
{
    // The file, and a copy with `simplify_equations: false` in its planning section.
    const std::string file = std::string(SINGULARIS_MODELS_DIR) + "/../../benchmarks/planning/three-rpr-cuik.yaml";
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    ASSERT_NE(yaml.find("\nplanning:\n"), std::string::npos);
    yaml.replace(yaml.find("\nplanning:\n"), 11, "\nplanning:\n  simplify_equations: false\n");
    const std::string plainFile = testing::TempDir() + "/three-rpr-plain.yaml";
    std::ofstream(plainFile) << yaml;
    for (const bool simplify : {true, false})
    {
        const planners::PlanningProblem problem = planners::loadPlanningProblem(simplify ? file : plainFile);
        EXPECT_EQ(problem.simplifyEquations, simplify);
        planners::PlanningContext context = planners::makePlanningContext(problem, planners::ConstrainedSpaceType::Projected);
        auto planner = std::make_shared<planners::AtlasAStar>(context.setup->getSpaceInformation());
        planners::configurePlanner(*planner, problem, context);
        context.setup->setPlanner(planner);
        EXPECT_EQ(context.constraint->getAmbientDimension(), simplify ? 11u : 15u);
        ASSERT_EQ(context.setup->solve(60.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << simplify;
        const auto states = test::pathStates(context.setup->getSolutionPath());
        const test::PathCheck r = test::checkPath(*context.constraint, planners::fixedEquations(problem), states);
        EXPECT_LT(r.maxResidual, 1e-8) << simplify;
        EXPECT_GE(r.minAbsDet, 1.0 / problem.bMax) << simplify;
        EXPECT_EQ(r.offBranch, 0) << simplify;
        EXPECT_EQ(r.denseOffBranch, 0) << simplify;
        EXPECT_LE(r.maxStep, problem.delta + 1e-9) << simplify;
        // The two ends are the same leg lengths in the other assembly mode.
        const Eigen::VectorXd qs = context.constraint->configuration(states.front());
        const Eigen::VectorXd qg = context.constraint->configuration(states.back());
        EXPECT_LT((qs - problem.startConfiguration).norm(), 1e-6) << simplify;
        EXPECT_LT((qg - problem.goalConfiguration).norm(), 1e-6) << simplify;
        RecordProperty(simplify ? "charts_simplified" : "charts_plain", std::to_string(planner->atlas()->chartCount()));
    }
}
