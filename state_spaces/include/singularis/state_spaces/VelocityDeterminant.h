#pragma once

#include <vector>

#include <Eigen/Core>

#include "singularis/mechanisms/Formulation.h"
#include "singularis/solver/DenseLu.h"
#include "singularis/solver/ExpressionTape.h"

namespace singularis::state_spaces
{
    /** det(L_y(q)) or det(L_z(q)) (Sect. 2.1) and its gradient, from the symbolic L(q).

        The gradient uses Jacobi's formula ∂det/∂q_k = tr(adj(L_y) ∂L_y/∂q_k), with ∂L_y/∂q_k
        from the symbolic derivatives of the entries of L (computed once, here, and compiled with
        the entries into ExpressionTapes that share common subexpressions). adj(L_y) is
        det·L_y⁻¹ from one LU factorisation (only its columns r where row r of L_y depends on q,
        the only ones the formula reads), or, when L_y is nearly singular (smallest LU pivot
        below 1e-11 times the largest), the SVD form
        adj(UΣVᵀ) = det(U)det(V)·V adj(Σ) Uᵀ, which stays finite on the singularity locus.
        Blocks of order up to 3 take det and adj(L_y) from their cofactors instead, exact
        everywhere and cheaper than any factorisation.

        Evaluation reuses scratch memory and remembers the last q, so F(x) and F_x(x) at the same
        point (one Newton step) factorise L_y once. Not thread-safe: use one per thread. */
    class VelocityDeterminant
    {
    public:
        /** The square block of `velocity` made of `columns` (yColumns() or zColumns()), over
            `variables` configuration variables. Throws std::invalid_argument if it is not square. */
        VelocityDeterminant(const mechanisms::VelocityEquation &velocity, const std::vector<int> &columns,
                            int variables);

        /** det of the block at q. */
        double value(const Eigen::Ref<const Eigen::VectorXd> &q) const;

        /** det of the block at q; writes ∂det/∂q into `gradient` (size variables). */
        double valueAndGradient(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::Ref<Eigen::VectorXd> gradient) const;

        int size() const
        {
            return size_;
        }

    private:
        struct Position
        {
            int row;
            int column;
        };
        struct Derivative
        {
            int row;
            int column;
            int variable;
        };

        static constexpr int kCofactorOrder = 3;  ///< blocks up to this order use cofactors

        void eliminateConstantRows();
        void factorise(const Eigen::Ref<const Eigen::VectorXd> &q) const;
        void adjugate() const;

        int size_;
        int variables_;
        Eigen::MatrixXd constantPart_;       ///< entries that do not depend on q
        std::vector<Position> entries_;      ///< entries that do, in the order of entryTape_
        std::vector<Derivative> derivatives_;///< in the order of derivativeTape_
        std::vector<int> derivativeRows_;    ///< rows with an entry that depends on q: the columns of adj(L) used
        solver::ExpressionTape entryTape_;
        solver::ExpressionTape derivativeTape_;
        mutable std::vector<double> values_;
        mutable std::vector<double> scratch_;

        mutable Eigen::VectorXd lastQ_;
        mutable bool factorised_ = false;
        mutable bool adjugateReady_ = false;
        mutable double det_ = 0.0;
        mutable Eigen::MatrixXd matrix_;
        mutable bool matrixReady_ = false;  ///< matrix_ holds L at the last q
        mutable Eigen::MatrixXd adjugate_;
        mutable solver::DenseLu lu_;  ///< of S when constant rows are eliminated, of the block otherwise

        // Rows of L that do not depend on q ([C1 C2] in the column order columns_) are
        // eliminated once; only the Schur complement S = V2 − V1 C1⁻¹C2 of the varying rows V is
        // factorised per q. Empty varyingRows_: no constant row, or they are dependent.
        std::vector<int> varyingRows_;
        std::vector<int> varyingIndex_;  ///< position in varyingRows_ of each row, −1 if constant
        std::vector<int> columns_;       ///< the columns of C1, then the others
        std::vector<int> columnPosition_;///< position of each column in columns_
        Eigen::MatrixXd varyingTemplate_;///< [V1 V2] with the entries that depend on q zeroed
        mutable Eigen::MatrixXd varying_;///< [V1 V2] at the last q
        Eigen::MatrixXd eliminated_;     ///< C1⁻¹C2
        double constantFactor_ = 1.0;    ///< ±det(C1), with the signs of both permutations
        double constantPivot_ = 0.0;     ///< largest LU pivot of C1
        mutable Eigen::MatrixXd schur_;
        mutable Eigen::VectorXd unit_;
    };
}
