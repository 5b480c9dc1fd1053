#include <cmath>

#include <gtest/gtest.h>

#include "singularis/solver/ExpressionParser.h"
#include "singularis/solver/System.h"

using namespace singularis::solver;

namespace
{
    System lemniscateAndCircle()
    {
        System s;
        s.addVariable("x", {-2.0, 2.0});
        s.addVariable("y", {-2.0, 2.0});
        s.addVariable("z", {-1.0, 3.0});
        const SymbolResolver resolve = [&](const std::string &n) -> std::optional<Expression> {
            const int i = s.variableIndex(n);
            return i < 0 ? std::nullopt : std::optional<Expression>(Expression::variable(i));
        };
        s.addEquation(parseEquation("y^4 = y^2 - x^2", resolve), "Gerono");
        s.addEquation(parseEquation("x^2 + y^2 + z^2 = 4*sin(z) + sqrt(x^2 + 1)", resolve), "mixed");
        return s;
    }
}

TEST(System, RejectsDuplicateNamesAndEmptyRanges)
{
    System s;
    s.addVariable("x", {0.0, 1.0});
    EXPECT_THROW(s.addVariable("x", {0.0, 1.0}), std::invalid_argument);
    EXPECT_THROW(s.addVariable("y", {1.0, 1.0}), std::invalid_argument);
    EXPECT_THROW(s.addVariable("y", {2.0, 1.0}), std::invalid_argument);
    EXPECT_THROW(s.addVariable("y", {0.0, INFINITY}), std::invalid_argument);
    EXPECT_EQ(s.variableIndex("x"), 0);
    EXPECT_EQ(s.variableIndex("nope"), -1);
}

TEST(System, EvaluatesEquationsAtAPoint)
{
    const System s = lemniscateAndCircle();
    const Eigen::Vector3d x(0.3, -0.7, 1.1);
    const Eigen::VectorXd f = s.evaluate(x);
    EXPECT_NEAR(f[0], std::pow(-0.7, 4) - (0.49 - 0.09), 1e-15);
    EXPECT_NEAR(f[1], 0.09 + 0.49 + 1.21 - 4.0 * std::sin(1.1) - std::sqrt(1.09), 1e-14);
    EXPECT_DOUBLE_EQ(s.residual(x), std::max(std::abs(f[0]), std::abs(f[1])));
}

TEST(System, SparseJacobianMatchesCentralDifferences)
{
    const System s = lemniscateAndCircle();
    const Eigen::Vector3d x(0.3, -0.7, 1.1);
    const Eigen::MatrixXd J = Eigen::MatrixXd(s.jacobian(x));
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k)
    {
        Eigen::VectorXd xp = x, xm = x;
        xp[k] += h;
        xm[k] -= h;
        const Eigen::VectorXd d = (s.evaluate(xp) - s.evaluate(xm)) / (2 * h);
        for (int i = 0; i < 2; ++i)
            EXPECT_NEAR(J(i, k), d[i], 1e-7 * std::max(1.0, std::abs(d[i])));
    }
    // The Gerono equation does not depend on z: its entry is structurally zero.
    EXPECT_EQ(s.jacobianNonZeros(), 5u);
    Eigen::MatrixXd dense;
    s.denseJacobian(x, dense);
    EXPECT_TRUE(dense.isApprox(J));
}
