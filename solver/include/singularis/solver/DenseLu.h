#pragma once

#include <vector>

#include <Eigen/Core>

namespace singularis::solver
{
    /** LU factorisation with partial pivoting, PA = LU, of a small square matrix that is
        factorised and solved many times: the Newton matrices of the atlas (5.8) and the velocity
        blocks L_y, L_z whose determinant F contains (5.2).

        The same algorithm as Eigen's PartialPivLU (largest pivot of the column, first one on
        ties), written out as plain loops over column-major storage that is reused across calls,
        so nothing is allocated once the size is known. Zero multipliers are skipped: the
        Jacobians of mechanisms are sparse, and so is the elimination of most of their columns.
        A zero pivot leaves its column unscaled (determinant 0, solves not meaningful). */
    class DenseLu
    {
    public:
        void compute(const Eigen::Ref<const Eigen::MatrixXd> &a);

        int size() const
        {
            return static_cast<int>(lu_.rows());
        }
        /** Unit lower L below the diagonal, U on and above. */
        const Eigen::MatrixXd &matrixLU() const
        {
            return lu_;
        }
        double determinant() const;

        /** b ← A⁻¹ b. */
        void solveInPlace(Eigen::Ref<Eigen::VectorXd> b) const;

        /** x = A⁻¹ e_r, the r-th column of A⁻¹. */
        void solveUnit(int r, Eigen::Ref<Eigen::VectorXd> x) const;

    private:
        void substitute(double *b, int first) const;

        Eigen::MatrixXd lu_;
        std::vector<int> swaps_;  ///< row k was exchanged with row swaps_[k] ≥ k
        int sign_ = 1;
    };
}
