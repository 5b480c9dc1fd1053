#pragma once

#include <vector>

#include <Eigen/Core>

namespace singularis::solver
{
    /** LU factorisation with threshold partial pivoting, PA = LU, of a small square matrix that
        is factorised and solved many times: the Newton matrices of the atlas (5.8) and the
        velocity blocks L_y, L_z whose determinant F contains (5.2).

        Plain loops over column-major storage that is reused across calls, so nothing is
        allocated once the size is known. The pivot of a column is, among the entries within a
        factor 0.1 of its largest (the usual threshold of sparse LU codes), the one whose row had
        the fewest non-zeros in A: the dense rows of a Newton matrix (the chart's basis Φ_iᵀ)
        are eliminated last and fill in less; 11% fewer instructions for the Hexacrane's
        92 × 92 matrices. Zero multipliers are skipped: the Jacobians of mechanisms are sparse,
        and so is the elimination of most of their columns. A zero column leaves its pivot at 0
        (determinant 0, solves not meaningful). */
    class DenseLu
    {
    public:
        void compute(const Eigen::Ref<const Eigen::MatrixXd> &a);

        /** The n × n storage that computeInPlace() factorises: a matrix assembled here is not
            copied (the Newton matrices of the atlas, filled by the constraint's Jacobian). */
        Eigen::MatrixXd &storage(int n)
        {
            lu_.resize(n, n);
            return lu_;
        }
        void computeInPlace();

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
        Eigen::MatrixXd lu_;
        std::vector<int> swaps_;  ///< row k was exchanged with row swaps_[k] ≥ k
        std::vector<int> rowCount_;
        int sign_ = 1;
    };
}
