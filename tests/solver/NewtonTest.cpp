#include <cmath>

#include <gtest/gtest.h>

#include "singularis/solver/Newton.h"

using namespace singularis::solver;

TEST(Newton, ProjectsOntoTheUnitSphereNearTheSeed)
{
    System s;
    const Expression x = Expression::variable(s.addVariable("x", {-2, 2}));
    const Expression y = Expression::variable(s.addVariable("y", {-2, 2}));
    const Expression z = Expression::variable(s.addVariable("z", {-2, 2}));
    s.addEquation(x * x + y * y + z * z - 1.0, "sphere");
    Eigen::VectorXd q(3);
    q << 0.9, 0.3, -0.2;
    const Eigen::VectorXd seed = q;
    const NewtonResult r = newtonSolve(s, q);
    ASSERT_TRUE(r.converged);
    EXPECT_LT(r.residual, 1e-12);
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    // A minimum-norm step from the seed moves along the normal: the result is the radial projection.
    EXPECT_LT((q - seed.normalized()).norm(), 1e-9);
}

TEST(Newton, SolvesASquareSystemQuadratically)
{
    // Circle ∩ line: x² + y² = 1, x = y; the root near (1, 1) is (1/√2, 1/√2).
    System s;
    const Expression x = Expression::variable(s.addVariable("x", {-2, 2}));
    const Expression y = Expression::variable(s.addVariable("y", {-2, 2}));
    s.addEquation(x * x + y * y - 1.0);
    s.addEquation(x - y);
    Eigen::VectorXd q(2);
    q << 1.0, 0.9;
    const NewtonResult r = newtonSolve(s, q);
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(q[0], std::sqrt(0.5), 1e-14);
    EXPECT_NEAR(q[1], std::sqrt(0.5), 1e-14);
    EXPECT_LE(r.iterations, 8);
}

TEST(Newton, ReportsFailureOnAnInconsistentSystem)
{
    System s;
    const Expression x = Expression::variable(s.addVariable("x", {-2, 2}));
    s.addEquation(x * x + 1.0);  // no real root
    Eigen::VectorXd q(1);
    q << 0.5;
    const NewtonResult r = newtonSolve(s, q);
    EXPECT_FALSE(r.converged);
    EXPECT_GE(r.residual, 1.0 - 1e-12);
}
