#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "singularis/solver/DenseLu.h"

using singularis::solver::DenseLu;

namespace
{
    /** A sparse, badly ordered matrix, as mechanism Jacobians are: pivoting is needed. */
    Eigen::MatrixXd sparseMatrix(int n)
    {
        Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
        for (int i = 0; i < n; ++i)
        {
            a(i, (i + 1) % n) = 1.0 + 0.1 * i;
            a(i, (3 * i) % n) -= 2.0 - 0.05 * i;
        }
        a(0, 0) = 0.0;
        return a;
    }
}

TEST(DenseLu, DeterminantAndSolvesAgreeWithEigensPartialPivLU)
{
    for (const Eigen::MatrixXd &a : {Eigen::MatrixXd(sparseMatrix(7)), Eigen::MatrixXd(Eigen::MatrixXd::Random(12, 12))})
    {
        const Eigen::PartialPivLU<Eigen::MatrixXd> reference(a);
        DenseLu lu;
        lu.compute(a);
        EXPECT_NEAR(lu.determinant(), reference.determinant(), 1e-12 * std::abs(reference.determinant()));
        const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(a.rows(), -1.0, 2.0);
        Eigen::VectorXd x = b;
        lu.solveInPlace(x);
        EXPECT_LT((a * x - b).norm(), 1e-12 * b.norm() * a.norm());
        Eigen::VectorXd column(a.rows());
        for (int r = 0; r < a.rows(); ++r)
        {
            lu.solveUnit(r, column);
            EXPECT_LT((a * column - Eigen::VectorXd::Unit(a.rows(), r)).norm(), 1e-12 * a.norm());
        }
    }
}

TEST(DenseLu, SingularMatrixHasZeroDeterminant)
{
    Eigen::MatrixXd a = sparseMatrix(5);
    a.row(3) = 2.0 * a.row(1);
    a.col(2).setZero();
    DenseLu lu;
    lu.compute(a);
    EXPECT_EQ(lu.determinant(), 0.0);
}
