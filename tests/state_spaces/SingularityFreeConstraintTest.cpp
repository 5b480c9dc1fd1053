// The singularity-free manifold M of Sect. 5.2 as an OMPL constraint.
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "../planners/PlanningTestUtils.h"
#include "singularis/state_spaces/CSpaceConstraint.h"
#include "singularis/state_spaces/SingularityFreeConstraint.h"
#include "singularis/state_spaces/VelocityDeterminant.h"

using namespace singularis;
using state_spaces::Avoid;

namespace
{
    /** Max relative deviation of the analytic Jacobian from central differences at points near C
        (a configuration perturbed by up to 0.05, b drawn in [-b_max, b_max]). */
    double jacobianError(const state_spaces::MechanismConstraint &c, const Eigen::VectorXd &q, double bMax, unsigned seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        const int n = static_cast<int>(c.getAmbientDimension()), k = static_cast<int>(c.getCoDimension());
        double worst = 0.0;
        for (int trial = 0; trial < 5; ++trial)
        {
            Eigen::VectorXd x(n);
            x.head(c.coordinateDimension()) = c.lift(q).head(c.coordinateDimension());
            for (int i = 0; i < c.coordinateDimension(); ++i)
                x[i] += 0.05 * u(rng);
            for (int i = c.coordinateDimension(); i < n; ++i)
                x[i] = bMax * u(rng);
            Eigen::MatrixXd J(k, n);
            c.jacobian(x, J);
            const Eigen::MatrixXd N = test::numericalJacobian(c, x);
            worst = std::max(worst, (J - N).lpNorm<Eigen::Infinity>() / std::max(1.0, N.lpNorm<Eigen::Infinity>()));
        }
        return worst;
    }
}

TEST(SingularityFreeConstraint, SinusoidHasTheBookDeterminant)  // Sect. 5.4: det Φ_y = 2αβ q3 sin(β(q2² + q3²))
{
    const auto file = test::loadModel("sinusoid");
    const state_spaces::SingularityFreeConstraint c(file.formulation, 12.0);
    EXPECT_EQ(c.getAmbientDimension(), 4u);
    EXPECT_EQ(c.getManifoldDimension(), 2u);
    const Eigen::VectorXd q = test::configuration(file, {{"q2", -4.325}, {"q3", -0.378}});
    const double det = 2 * 0.5 * 0.25 * q[2] * std::sin(0.25 * (q[1] * q[1] + q[2] * q[2]));
    EXPECT_NEAR(c.determinant(q), det, 1e-12);
    // |b| ≈ 10.6 at the CUIK query (method.md 4.4), inside b_max = 12.
    const Eigen::VectorXd x = c.lift(q);
    EXPECT_NEAR(std::abs(x[3]), 10.6, 0.05);
    EXPECT_TRUE(c.isSatisfied(x));
    EXPECT_TRUE(c.inDomain(x));
}

TEST(SingularityFreeConstraint, AnalyticJacobianMatchesCentralDifferences)
{
    const auto sinusoid = test::loadModel("sinusoid");
    const Eigen::VectorXd qs = test::configuration(sinusoid, {});
    EXPECT_LT(jacobianError(state_spaces::SingularityFreeConstraint(sinusoid.formulation, 12.0), qs, 12.0, 1), 1e-6);
    EXPECT_LT(jacobianError(state_spaces::CSpaceConstraint(sinusoid.formulation), qs, 0.0, 2), 1e-6);

    auto rrr = test::loadModel("three-rrr-base");
    mechanisms::checkMobility(rrr);
    const Eigen::VectorXd q = test::configuration(rrr, {});
    const std::vector<solver::Expression> fixed = rrr.formulation->fixingEquations({{"out.theta", 0.0}});
    for (Avoid avoid : {Avoid::Forward, Avoid::Inverse, Avoid::Both})
    {
        const state_spaces::SingularityFreeConstraint c(rrr.formulation, 3.333, avoid, fixed);
        EXPECT_LT(jacobianError(c, q, 3.333, 3), 1e-6) << state_spaces::toString(avoid);
    }
    const state_spaces::SingularityFreeConstraint full(rrr.formulation, 3.333);
    EXPECT_EQ(full.getManifoldDimension(), 3u);
    EXPECT_LT(jacobianError(full, q, 3.333, 4), 1e-6);
}

TEST(VelocityDeterminant, EliminatingConstantRowsKeepsDetAndGradient)  // the CuikSuite's 3-RPR: 8 of 12 rows of Φ_y are constant
{
    auto rpr = mechanisms::loadMechanismFile(std::string(SINGULARIS_MODELS_DIR) +
                                             "/../../benchmarks/planning/three-rpr-cuik.yaml");
    const Eigen::VectorXd q = test::configuration(rpr, {{"L2", 15.38}, {"L3", 12.0}});
    const state_spaces::SingularityFreeConstraint c(rpr.formulation, 3.125e-6);
    const state_spaces::CSpaceConstraint cspace(rpr.formulation, {}, state_spaces::Avoid::Forward, false);
    // Independent reference: det of the y columns (all but the inputs L2, L3) of the analytic Φ_q.
    Eigen::MatrixXd phiQ(cspace.getCoDimension(), cspace.getAmbientDimension());
    cspace.jacobian(q, phiQ);
    const Eigen::MatrixXd phiY = phiQ.rightCols(phiQ.cols() - 2);
    for (const Eigen::VectorXd &at : {q, Eigen::VectorXd(q + 0.01 * Eigen::VectorXd::Ones(q.size()))})
    {
        cspace.jacobian(at, phiQ);
        const double reference = Eigen::MatrixXd(phiQ.rightCols(phiQ.cols() - 2)).determinant();
        EXPECT_NEAR(c.determinant(at), reference, 1e-10 * std::abs(reference));
    }
    EXPECT_GT(std::abs(phiY.determinant()), 1.0 / 3.125e-6 * 0.9);
    EXPECT_LT(jacobianError(c, q, 1.0 / std::abs(phiY.determinant()), 5), 1e-6);
}

TEST(SingularityFreeConstraint, LiftAndProjectionLieOnTheManifold)
{
    auto rrr = test::loadModel("three-rrr-base");
    mechanisms::checkMobility(rrr);
    const Eigen::VectorXd q = test::configuration(rrr, {{"out.theta", 0.0}});
    auto c = std::make_shared<state_spaces::SingularityFreeConstraint>(
        rrr.formulation, 3.333, Avoid::Forward, rrr.formulation->fixingEquations({{"out.theta", 0.0}}));
    const Eigen::VectorXd x = c->lift(q);
    Eigen::VectorXd f(c->getCoDimension());
    c->function(x, f);
    EXPECT_LT(f.lpNorm<Eigen::Infinity>(), 1e-9);
    EXPECT_NEAR(x[c->bIndex()] * c->determinant(q), 1.0, 1e-12);
    // Projection (minimum-norm Newton) of points near M lands on M, in the same component.
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.02);
    for (int trial = 0; trial < 20; ++trial)
    {
        Eigen::VectorXd y = x;
        for (int i = 0; i < y.size(); ++i)
            y[i] += noise(rng);
        ASSERT_TRUE(c->project(y));
        EXPECT_TRUE(c->isSatisfied(y));
        EXPECT_GT(c->determinant(c->configuration(y)) * c->determinant(q), 0.0);
    }
}

TEST(SingularityFreeConstraint, RejectsMissingBlocksAndBadBMax)
{
    const auto sinusoid = test::loadModel("sinusoid");  // inputs only: no L_z
    EXPECT_THROW(state_spaces::SingularityFreeConstraint(sinusoid.formulation, 12.0, Avoid::Inverse), std::invalid_argument);
    EXPECT_THROW(state_spaces::SingularityFreeConstraint(sinusoid.formulation, 0.0), std::invalid_argument);
    EXPECT_EQ(state_spaces::parseAvoid("both"), Avoid::Both);
    EXPECT_FALSE(state_spaces::parseAvoid("none").has_value());
}

TEST(VelocityDeterminant, JacobiGradientStaysFiniteOnTheSingularityLocus)
{
    // L = [[x0, x1], [x1, x0]]: det = x0² − x1², singular on x0 = ±x1 where L⁻¹ does not exist.
    mechanisms::VelocityEquation L;
    L.rows = 2;
    L.cols = 2;
    const auto x0 = solver::Expression::variable(0), x1 = solver::Expression::variable(1);
    L.entries = {x0, x1, x1, x0};
    const state_spaces::VelocityDeterminant det(L, {0, 1}, 2);
    Eigen::VectorXd g(2);
    for (const Eigen::Vector2d &q : {Eigen::Vector2d(0.7, -0.2), Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(0.3, -0.3)})
    {
        EXPECT_NEAR(det.valueAndGradient(q, g), q[0] * q[0] - q[1] * q[1], 1e-14);
        EXPECT_NEAR(g[0], 2 * q[0], 1e-12);
        EXPECT_NEAR(g[1], -2 * q[1], 1e-12);
    }
    EXPECT_THROW(state_spaces::VelocityDeterminant(L, {0}, 2), std::invalid_argument);
}

TEST(VelocityDeterminant, CofactorAndFactorisedBlocksGiveEigensDeterminantAndItsDerivatives)
{
    // Blocks of order 1–3 (cofactors) and 4–5 (LU, with a constant row eliminated), entries
    // affine and quadratic in three variables; reference: Eigen's determinant and central
    // differences of it.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coefficient(-1.0, 1.0);
    const auto x = [](int k) { return solver::Expression::variable(k); };
    for (int n = 1; n <= 5; ++n)
    {
        mechanisms::VelocityEquation L;
        L.rows = L.cols = n;
        std::vector<Eigen::Vector4d> affine;  // entry = c0 + c1 x0 + c2 x1 + c3 x2·x0
        for (int e = 0; e < n * n; ++e)
        {
            Eigen::Vector4d c(coefficient(rng) + (e % (n + 1) == 0 ? 2.0 : 0.0), coefficient(rng), coefficient(rng),
                              coefficient(rng));
            if (n >= 4 && e < n)
                c.tail(3).setZero();  // row 0 is constant
            affine.push_back(c);
            L.entries.push_back(c[0] + c[1] * x(0) + c[2] * x(1) + c[3] * x(2) * x(0));
        }
        const auto reference = [&](const Eigen::Vector3d &q) {
            Eigen::MatrixXd m(n, n);
            for (int e = 0; e < n * n; ++e)
            {
                const Eigen::Vector4d &c = affine[static_cast<std::size_t>(e)];
                m(e / n, e % n) = c[0] + c[1] * q[0] + c[2] * q[1] + c[3] * q[2] * q[0];
            }
            return m.determinant();
        };
        std::vector<int> columns(static_cast<std::size_t>(n));
        std::iota(columns.begin(), columns.end(), 0);
        const state_spaces::VelocityDeterminant det(L, columns, 3);
        Eigen::VectorXd g(3);
        for (int trial = 0; trial < 5; ++trial)
        {
            const Eigen::Vector3d q(coefficient(rng), coefficient(rng), coefficient(rng));
            const double expected = reference(q);
            EXPECT_NEAR(det.value(q), expected, 1e-12 * std::max(1.0, std::abs(expected))) << "order " << n;
            EXPECT_NEAR(det.valueAndGradient(q, g), expected, 1e-12 * std::max(1.0, std::abs(expected)));
            for (int k = 0; k < 3; ++k)
            {
                const double h = 1e-6;
                Eigen::Vector3d qp = q, qm = q;
                qp[k] += h;
                qm[k] -= h;
                EXPECT_NEAR(g[k], (reference(qp) - reference(qm)) / (2.0 * h), 1e-7) << "order " << n << ", q" << k;
            }
        }
    }
}
