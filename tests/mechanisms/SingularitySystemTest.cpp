// The singularity systems (2.7), (2.8), (2.12)–(2.17): sizes, variable order, and that known
// singular points (with the right λ) solve them while regular points do not.
#include <cmath>
#include <stdexcept>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "TestModels.h"
#include "singularis/mechanisms/Kinematics.h"
#include "singularis/mechanisms/SingularitySystem.h"
#include "singularis/solver/Newton.h"

using namespace singularis;
using mechanisms::SingularitySet;

namespace
{
    /** (q, λ, rates) as one point of the singularity system. */
    Eigen::VectorXd point(const Eigen::VectorXd &q, const Eigen::VectorXd &lambda, const Eigen::VectorXd &rates = {})
    {
        Eigen::VectorXd x(q.size() + lambda.size() + rates.size());
        x << q, lambda, rates;
        return x;
    }

    double inequality(const mechanisms::SingularitySystem &s, const Eigen::VectorXd &x)
    {
        return s.system.inequalities().at(0).function.evaluate(x);
    }

    /** Smallest residual of the system over unit λ on a fine circle (two λ components). */
    double smallestResidualOnCircle(const mechanisms::SingularitySystem &s, const Eigen::VectorXd &q)
    {
        double best = INFINITY;
        for (int k = 0; k < 3600; ++k)
        {
            const double t = 2 * M_PI * k / 3600;
            best = std::min(best, s.system.residual(point(q, Eigen::Vector2d(std::cos(t), std::sin(t)))));
        }
        return best;
    }
}

TEST(ThreeSliderSingularitySystems, HaveTheSizesOfTheBook)
{
    const auto file = test::loadModel("three-slider");
    const auto &f = *file.formulation;
    struct Expected
    {
        SingularitySet set;
        std::size_t variables, equations, inequalities;
    };
    // n_q = 3, Φ: 2 equations; L is 2 × 3 (u = yB, v = yA, p = xC).
    const Expected expected[] = {
        {SingularitySet::Forward, 3 + 2, 2 + 2 + 1, 0},     // (2.7)  L_y λ = 0, λ ∈ R²
        {SingularitySet::Inverse, 3 + 2, 2 + 2 + 1, 0},     // (2.8)
        {SingularitySet::RI, 3 + 2, 2 + 2 + 1, 1},          // (2.12) + (3.21)
        {SingularitySet::RO, 3 + 2, 2 + 2 + 1, 1},          // (2.13) + (3.22)
        {SingularitySet::IO, 3 + 2 + 1, 2 + 3 + 1, 1},      // (2.14) Lᵀλ = (m_u, 0, 0)
        {SingularitySet::II, 3 + 2 + 1, 2 + 3 + 1, 1},      // (2.15) Lᵀλ = (0, m_v, 0)
        {SingularitySet::RPM, 3 + 1, 2 + 2 + 1, 0},         // (2.16) L_p λ = 0, λ ∈ R¹
        {SingularitySet::IIM, 3 + 2, 2 + 3 + 1, 0},         // (2.17) Lᵀλ = 0
        {SingularitySet::CSpace, 3, 2, 0},
    };
    for (const auto &e : expected)
    {
        const auto s = mechanisms::buildSingularitySystem(f, e.set);
        EXPECT_EQ(s.system.numVariables(), e.variables) << toString(e.set);
        EXPECT_EQ(s.system.numEquations(), e.equations) << toString(e.set);
        EXPECT_EQ(s.system.inequalities().size(), e.inequalities) << toString(e.set);
        EXPECT_EQ(s.configurationVariables, 3);
        EXPECT_EQ(s.configurationEquations, 2);
        // Φ's variables first, with their names and ranges.
        for (int i = 0; i < 3; ++i)
        {
            EXPECT_EQ(s.system.variable(i).name, f.system().variable(i).name);
            EXPECT_EQ(s.system.variable(i).range.lo, f.system().variable(i).range.lo);
        }
        for (std::size_t i = 0; i < s.lambda.size(); ++i)
        {
            EXPECT_EQ(s.system.variable(s.lambda[i]).name, "lambda" + std::to_string(i + 1));
            EXPECT_EQ(s.system.variable(s.lambda[i]).range.lo, -1.0);
            EXPECT_EQ(s.system.variable(s.lambda[i]).range.hi, 1.0);
        }
        EXPECT_FALSE(s.description.empty());
    }
}

TEST(ThreeSliderSingularitySystems, ThePoint110SolvesForwardIOIIAndRPM)
{
    const auto file = test::loadModel("three-slider");
    const auto &f = *file.formulation;
    const Eigen::Vector3d q(1, 1, 0);  // (yA, yB, xC): L = [0 2 0; 2 0 0]
    // (2.7): L_y = [L_u L_p] = [0 0; 2 0], kernel (m_u, m_p) = (0, 1).
    const auto forward = mechanisms::buildSingularitySystem(f, SingularitySet::Forward);
    ASSERT_FALSE(forward.transposed);
    EXPECT_LT(forward.system.residual(point(q, Eigen::Vector2d(0, 1))), 1e-15);
    EXPECT_GT(forward.system.residual(point(q, Eigen::Vector2d(1, 0))), 1.0);

    // (2.14): Lᵀλ = (2λ2, 2λ1, 0) = (m_u, 0, 0): λ = (0, 1), m_u = 2.
    const auto io = mechanisms::buildSingularitySystem(f, SingularitySet::IO);
    ASSERT_EQ(io.rates.size(), 1u);
    EXPECT_EQ(io.system.variable(io.rates[0]).name, "mu.yB");
    const Eigen::VectorXd xio = point(q, Eigen::Vector2d(0, 1), Eigen::VectorXd::Constant(1, 2.0));
    EXPECT_LT(io.system.residual(xio), 1e-15);
    EXPECT_NEAR(inequality(io, xio), 4.0 - 1e-4, 1e-12);  // m_uᵀm_u − ε ≥ 0
    // The m_u range is the interval evaluation of 2 y_B λ_2 over y_B ∈ [−2, 2], λ_2 ∈ [−1, 1].
    EXPECT_NEAR(io.system.variable(io.rates[0]).range.lo, -4.0, 1e-12);
    EXPECT_NEAR(io.system.variable(io.rates[0]).range.hi, 4.0, 1e-12);

    // (2.15): Lᵀλ = (0, m_v, 0): λ = (1, 0), m_v = 2λ1 = 2.
    const auto ii = mechanisms::buildSingularitySystem(f, SingularitySet::II);
    EXPECT_EQ(ii.system.variable(ii.rates[0]).name, "mv.yA");
    EXPECT_LT(ii.system.residual(point(q, Eigen::Vector2d(1, 0), Eigen::VectorXd::Constant(1, 2.0))), 1e-15);
    EXPECT_GT(ii.system.residual(point(q, Eigen::Vector2d(0, 1), Eigen::VectorXd::Constant(1, 2.0))), 1.0);

    // (2.16): L_p = (2x_C, 2x_C) = 0.
    const auto rpm = mechanisms::buildSingularitySystem(f, SingularitySet::RPM);
    EXPECT_LT(rpm.system.residual(point(q, Eigen::VectorXd::Constant(1, -1.0))), 1e-15);

    // Not IIM: L has rank 2, so Lᵀλ = 0 has no unit solution.
    const auto iim = mechanisms::buildSingularitySystem(f, SingularitySet::IIM);
    EXPECT_GT(smallestResidualOnCircle(iim, q), 0.5);
}

TEST(ThreeSliderSingularitySystems, TheBifurcation001SolvesRIROAndIIM)
{
    const auto file = test::loadModel("three-slider");
    const auto &f = *file.formulation;
    const Eigen::Vector3d q(0, 0, 1);  // L = [0 0 2; 0 0 2]
    const auto iim = mechanisms::buildSingularitySystem(f, SingularitySet::IIM);
    const Eigen::Vector2d left(1 / std::sqrt(2.0), -1 / std::sqrt(2.0));
    EXPECT_LT(iim.system.residual(point(q, left)), 1e-15);
    // (2.12): L_z λ = [0 2; 0 2] (m_v, m_p) = 0 with λ = (1, 0): m_v ≠ 0.
    const auto ri = mechanisms::buildSingularitySystem(f, SingularitySet::RI);
    EXPECT_LT(ri.system.residual(point(q, Eigen::Vector2d(1, 0))), 1e-15);
    EXPECT_GT(inequality(ri, point(q, Eigen::Vector2d(1, 0))), 0.0);
    const auto ro = mechanisms::buildSingularitySystem(f, SingularitySet::RO);
    EXPECT_LT(ro.system.residual(point(q, Eigen::Vector2d(-1, 0))), 1e-15);
    EXPECT_GT(inequality(ro, point(q, Eigen::Vector2d(-1, 0))), 0.0);
}

TEST(ThreeSliderSingularitySystems, RegularPointsSolveNone)
{
    const auto file = test::loadModel("three-slider");
    const auto &f = *file.formulation;
    const Eigen::Vector3d q(0.6, -0.6, 0.8);  // on C, det L_y = −4 x_C y_B ≠ 0, det L_z ≠ 0
    ASSERT_LT(f.system().residual(q), 1e-15);
    for (const SingularitySet set : {SingularitySet::Forward, SingularitySet::Inverse, SingularitySet::RI,
                                     SingularitySet::RO, SingularitySet::IIM})
    {
        const auto s = mechanisms::buildSingularitySystem(f, set);
        EXPECT_GT(smallestResidualOnCircle(s, q), 0.1) << toString(set);
    }
}

TEST(ThreeSliderSingularitySystems, TheRatesOfIOCarryTheNonzeroCondition)
{
    // At the bifurcation (0, 0, 1), Lᵀλ = 0 for λ ∝ (1, −1): an IIM point, where m_u = 0, which
    // (3.22) excludes from IO although the equalities of (2.14) hold.
    const auto file = test::loadModel("three-slider");
    const auto io = mechanisms::buildSingularitySystem(*file.formulation, SingularitySet::IO, {2e-3, {}, true, {}});
    const Eigen::VectorXd x = point(Eigen::Vector3d(0, 0, 1), Eigen::Vector2d(1, -1) / std::sqrt(2.0),
                                    Eigen::VectorXd::Zero(1));
    EXPECT_LT(io.system.residual(x), 1e-15);
    EXPECT_NEAR(inequality(io, x), -2e-3, 1e-15);
}

TEST(SingularitySystems, SetsNeedTheBlocksTheyAreDefinedFrom)
{
    const auto sinusoid = test::loadModel("sinusoid");  // inputs q1, q2; no outputs
    try
    {
        mechanisms::buildSingularitySystem(*sinusoid.formulation, SingularitySet::Inverse);
        FAIL() << "no error";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "inverse singularities need outputs: the file has none");
    }
    for (const SingularitySet set : {SingularitySet::RI, SingularitySet::RO, SingularitySet::IO, SingularitySet::RPM})
        EXPECT_THROW(mechanisms::buildSingularitySystem(*sinusoid.formulation, set), std::invalid_argument)
            << toString(set);
    EXPECT_NO_THROW(mechanisms::buildSingularitySystem(*sinusoid.formulation, SingularitySet::Forward));
    EXPECT_NO_THROW(mechanisms::buildSingularitySystem(*sinusoid.formulation, SingularitySet::II));
    EXPECT_NO_THROW(mechanisms::buildSingularitySystem(*sinusoid.formulation, SingularitySet::IIM));
    EXPECT_THROW(mechanisms::buildSingularitySystem(*sinusoid.formulation, SingularitySet::Forward, {0.0, {}, true, {}}),
                 std::invalid_argument);
}

TEST(SingularitySystems, SetNamesRoundTrip)
{
    for (const SingularitySet set : mechanisms::kSingularityTypes)
        EXPECT_EQ(mechanisms::parseSingularitySet(toString(set)), set);
    EXPECT_EQ(mechanisms::parseSingularitySet("cspace"), SingularitySet::CSpace);
    EXPECT_EQ(mechanisms::parseSingularitySet("Forward"), SingularitySet::Forward);
    EXPECT_EQ(mechanisms::parseSingularitySet("rpm"), SingularitySet::RPM);
    EXPECT_THROW(mechanisms::parseSingularitySet("sideways"), std::invalid_argument);
}

TEST(SinusoidSingularitySystems, ForwardIsDetPhiYTimesLambda)
{
    // L_y = ∂Φ/∂q3 = 2αβ q3 sin(β(q2² + q3²)) (Sect. 5.4): one λ, λ² = 1.
    const auto file = test::loadModel("sinusoid");
    const auto s = mechanisms::buildSingularitySystem(*file.formulation, SingularitySet::Forward);
    ASSERT_EQ(s.lambda.size(), 1u);
    EXPECT_EQ(s.system.numEquations(), 3u);
    const double q2 = 1.3, q3 = 0.0, q1 = 0.5 * std::cos(0.25 * q2 * q2);
    EXPECT_LT(s.system.residual(Eigen::Vector4d(q1, q2, q3, 1.0)), 1e-15);
    const double r3 = 0.7, q1r = 0.5 * std::cos(0.25 * (q2 * q2 + r3 * r3));
    EXPECT_NEAR(s.system.residual(Eigen::Vector4d(q1r, q2, r3, 1.0)),
                std::abs(2 * 0.5 * 0.25 * r3 * std::sin(0.25 * (q2 * q2 + r3 * r3))), 1e-14);
}

TEST(ThreeRRRSingularitySystems, ForwardUsesTheReducedBlockOf328)
{
    // L_y = [L_u L_p] has −I_3 on m_u in the output rows (3.27): in L_yᵀλ = 0 these columns force
    // the three output-row components of λ to zero, leaving the 6 × 6 block of (3.28).
    auto file = test::loadModel("three-rrr");
    mechanisms::checkMobility(file);
    const auto &f = *file.formulation;
    const auto s = mechanisms::buildSingularitySystem(f, SingularitySet::Forward);
    EXPECT_TRUE(s.transposed);
    EXPECT_EQ(s.eliminated, 3);
    EXPECT_EQ(s.lambda.size(), 6u);
    EXPECT_EQ(s.system.numVariables(), 14u + 6u);
    EXPECT_EQ(s.system.numEquations(), 11u + 6u + 1u);

    // The θ8 = 0 slice is forward singular (the model's note): the left null vector of L_y there,
    // restricted to the kept rows, solves the system.
    const auto c = mechanisms::solveConfiguration(f, {{"out.theta", 0.0}}, file.seed);
    ASSERT_TRUE(c.converged);
    const auto v = mechanisms::analyseVelocity(f, c.q);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(v.Ly, Eigen::ComputeFullU);
    ASSERT_LT(svd.singularValues()[8], 1e-9);
    const Eigen::VectorXd w = svd.matrixU().col(8);
    EXPECT_LT(w.head(3).norm(), 1e-9);
    EXPECT_LT(s.system.residual(point(c.q, w.tail(6))), 1e-9);

    // Off the slice the best unit λ leaves a residual of the order of σ_min(L_y).
    const auto regular = mechanisms::solveConfiguration(f, {}, file.seed);
    const auto vr = mechanisms::analyseVelocity(f, regular.q);
    ASSERT_GT(vr.sigmaMinLy, 1e-3);
    Eigen::JacobiSVD<Eigen::MatrixXd> svdr(vr.Ly, Eigen::ComputeFullU);
    EXPECT_GT(s.system.residual(point(regular.q, svdr.matrixU().col(8).tail(6).normalized())), 1e-4);

    // The inverse system keeps the book's form: no constant rows in L_z (3.29).
    const auto inverse = mechanisms::buildSingularitySystem(f, SingularitySet::Inverse);
    EXPECT_EQ(inverse.lambda.size(), 9u);
    EXPECT_EQ(inverse.system.numEquations(), 11u + 9u + 1u);
}

TEST(ThreeRRRSingularitySystems, ExtraEquationsCutASlice)
{
    auto file = test::loadModel("three-rrr");
    mechanisms::checkMobility(file);
    const auto &f = *file.formulation;
    mechanisms::SingularitySystemOptions options;
    options.extraEquations = f.fixingEquations({{"out.theta", 0.3}});
    const auto s = mechanisms::buildSingularitySystem(f, SingularitySet::Forward, options);
    EXPECT_EQ(s.configurationEquations, 12);
    EXPECT_EQ(s.configuration.numEquations(), 12u);
    EXPECT_EQ(s.system.numEquations(), 12u + 6u + 1u);
    EXPECT_EQ(s.system.equations()[11].label, "fixed");
}

TEST(TwoDofSingularitySystems, IIMDropsTheRowsOfXAndY)
{
    // Equation form, L = Φ_q (6 × 8): x and y appear only in the last two equations, with
    // coefficient 1, so Lᵀλ = 0 forces λ5 = λ6 = 0.
    const auto file = test::loadModel("two-dof");
    const auto s = mechanisms::buildSingularitySystem(*file.formulation, SingularitySet::IIM);
    EXPECT_EQ(s.eliminated, 2);
    EXPECT_EQ(s.lambda.size(), 4u);
    EXPECT_EQ(s.system.numVariables(), 8u + 4u);
    EXPECT_EQ(s.system.numEquations(), 6u + 6u + 1u);
    const auto rpm = mechanisms::buildSingularitySystem(*file.formulation, SingularitySet::RPM);
    EXPECT_EQ(rpm.lambda.size(), 4u);  // L_p: θB, θC, θD, θG
    EXPECT_EQ(rpm.system.numEquations(), 6u + 6u + 1u);
}
