#include "singularis/state_spaces/VelocityDeterminant.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <Eigen/LU>
#include <Eigen/SVD>

namespace singularis::state_spaces
{
    VelocityDeterminant::VelocityDeterminant(const mechanisms::VelocityEquation &velocity,
                                             const std::vector<int> &columns, int variables)
      : size_(static_cast<int>(columns.size())), variables_(variables)
    {
        if (size_ != velocity.rows)
            throw std::invalid_argument("the velocity block is " + std::to_string(velocity.rows) + " x " +
                                        std::to_string(size_) + ", not square");
        constantPart_ = Eigen::MatrixXd::Zero(size_, size_);
        std::vector<solver::Expression> entries, derivatives;
        for (int r = 0; r < size_; ++r)
            for (int c = 0; c < size_; ++c)
            {
                const solver::Expression &e = velocity.at(r, columns[c]);
                if (e.isConstant())
                {
                    constantPart_(r, c) = e.constantValue();
                    continue;
                }
                entries_.push_back({r, c});
                entries.push_back(e);
                for (int k : e.variables())
                {
                    derivatives_.push_back({r, c, k});
                    derivatives.push_back(e.derivative(k));
                }
            }
        for (const Derivative &d : derivatives_)
            if (std::find(derivativeRows_.begin(), derivativeRows_.end(), d.row) == derivativeRows_.end())
                derivativeRows_.push_back(d.row);
        if (size_ > kCofactorOrder)
            eliminateConstantRows();
        entryTape_ = solver::ExpressionTape(entries);
        derivativeTape_ = solver::ExpressionTape(derivatives);
        values_.resize(std::max(entries.size(), derivatives.size()));
        scratch_.resize(std::max(entryTape_.scratchSize(), derivativeTape_.scratchSize()));
        matrix_.resize(size_, size_);
        adjugate_.resize(size_, size_);
        lastQ_.resize(variables_);
    }

    namespace
    {
        /** det of a block of order 1–3, its cofactor expansion. */
        double cofactorDeterminant(const Eigen::MatrixXd &m)
        {
            if (m.rows() == 1)
                return m(0, 0);
            if (m.rows() == 2)
                return m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
            return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
                   m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
        }

        /** adj(m) of order 1–3, the transposed matrix of cofactors: a polynomial in the entries,
            exact on the singularity locus too. */
        void cofactorAdjugate(const Eigen::MatrixXd &m, Eigen::MatrixXd &adjugate)
        {
            const auto n = m.rows();
            if (n == 1)
                adjugate(0, 0) = 1.0;
            else if (n == 2)
                adjugate << m(1, 1), -m(0, 1), -m(1, 0), m(0, 0);
            else
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j)
                        adjugate(i, j) = m((j + 1) % 3, (i + 1) % 3) * m((j + 2) % 3, (i + 2) % 3) -
                                         m((j + 1) % 3, (i + 2) % 3) * m((j + 2) % 3, (i + 1) % 3);
        }

        /** The sign of the permutation i ↦ order[i]. */
        double permutationSign(const std::vector<int> &order)
        {
            int inversions = 0;
            for (std::size_t i = 0; i < order.size(); ++i)
                for (std::size_t j = i + 1; j < order.size(); ++j)
                    inversions += order[i] > order[j];
            return inversions % 2 == 0 ? 1.0 : -1.0;
        }
    }

    void VelocityDeterminant::eliminateConstantRows()
    {
        std::vector<bool> varying(static_cast<std::size_t>(size_), false);
        for (const Position &e : entries_)
            varying[static_cast<std::size_t>(e.row)] = true;
        std::vector<int> rows;  // constant rows, then varying ones
        for (int r = 0; r < size_; ++r)
            if (!varying[static_cast<std::size_t>(r)])
                rows.push_back(r);
        const int constant = static_cast<int>(rows.size());
        if (constant == 0 || constant == size_)
            return;
        Eigen::MatrixXd c(constant, size_);
        for (int i = 0; i < constant; ++i)
            c.row(i) = constantPart_.row(rows[static_cast<std::size_t>(i)]);
        // Columns of a well-conditioned square block C1 of the constant rows, by full pivoting.
        const Eigen::FullPivLU<Eigen::MatrixXd> pivoted(c);
        if (pivoted.rank() < constant)
            return;  // det ≡ 0; the general path says so
        std::vector<int> columns;
        for (int i = 0; i < size_; ++i)
            columns.push_back(pivoted.permutationQ().indices()[i]);
        std::sort(columns.begin(), columns.begin() + constant);
        std::sort(columns.begin() + constant, columns.end());
        Eigen::MatrixXd c1(constant, constant), c2(constant, size_ - constant);
        for (int j = 0; j < constant; ++j)
            c1.col(j) = c.col(columns[static_cast<std::size_t>(j)]);
        for (int j = constant; j < size_; ++j)
            c2.col(j - constant) = c.col(columns[static_cast<std::size_t>(j)]);
        const Eigen::PartialPivLU<Eigen::MatrixXd> lu1(c1);
        eliminated_ = lu1.solve(c2);
        varyingIndex_.assign(static_cast<std::size_t>(size_), -1);
        for (int r = 0; r < size_; ++r)
            if (varying[static_cast<std::size_t>(r)])
            {
                varyingIndex_[static_cast<std::size_t>(r)] = static_cast<int>(rows.size()) - constant;
                rows.push_back(r);
            }
        varyingRows_.assign(rows.begin() + constant, rows.end());
        columns_ = columns;
        constantFactor_ = permutationSign(rows) * permutationSign(columns) * lu1.determinant();
        constantPivot_ = lu1.matrixLU().diagonal().cwiseAbs().maxCoeff();
        columnPosition_.resize(static_cast<std::size_t>(size_));
        for (int j = 0; j < size_; ++j)
            columnPosition_[static_cast<std::size_t>(columns_[static_cast<std::size_t>(j)])] = j;
        varyingTemplate_.resize(size_ - constant, size_);
        for (int a = 0; a < size_ - constant; ++a)
            for (int j = 0; j < size_; ++j)
                varyingTemplate_(a, j) = constantPart_(varyingRows_[static_cast<std::size_t>(a)], columns_[static_cast<std::size_t>(j)]);
        schur_.resize(size_ - constant, size_ - constant);
        unit_.resize(size_ - constant);
    }

    void VelocityDeterminant::factorise(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        if (factorised_ && std::memcmp(q.data(), lastQ_.data(), sizeof(double) * variables_) == 0)
            return;
        lastQ_ = q.head(variables_);
        entryTape_.evaluate(q.data(), values_.data(), scratch_.data());
        if (!varyingRows_.empty())
        {
            // det L = ±det(C1)·det(S), S = V2 − V1 C1⁻¹C2 with C1⁻¹C2 computed once; L itself is
            // assembled only if the SVD is needed (adjugate()).
            varying_ = varyingTemplate_;
            for (std::size_t i = 0; i < entries_.size(); ++i)
                varying_(varyingIndex_[static_cast<std::size_t>(entries_[i].row)],
                         columnPosition_[static_cast<std::size_t>(entries_[i].column)]) = values_[i];
            const int constant = static_cast<int>(eliminated_.rows());
            schur_ = varying_.rightCols(schur_.cols());
            schur_.noalias() -= varying_.leftCols(constant).lazyProduct(eliminated_);
            lu_.compute(schur_);
            det_ = constantFactor_ * lu_.determinant();
            matrixReady_ = false;
        }
        else if (size_ > 0)
        {
            matrix_ = constantPart_;
            for (std::size_t i = 0; i < entries_.size(); ++i)
                matrix_(entries_[i].row, entries_[i].column) = values_[i];
            matrixReady_ = true;
            if (size_ <= kCofactorOrder)
                det_ = cofactorDeterminant(matrix_);
            else
            {
                lu_.compute(matrix_);
                det_ = lu_.determinant();
            }
        }
        else
            det_ = 1.0;
        factorised_ = true;
        adjugateReady_ = false;
    }

    void VelocityDeterminant::adjugate() const
    {
        if (adjugateReady_)
            return;
        adjugateReady_ = true;
        if (size_ <= kCofactorOrder)
        {
            cofactorAdjugate(matrix_, adjugate_);
            return;
        }
        // The pivots of the LU say how far L is from singular, for free (an rcond estimate would
        // cost more than the inverse here).
        const auto pivots = lu_.matrixLU().diagonal().cwiseAbs();
        if (!varyingRows_.empty() && pivots.minCoeff() > 1e-11 * std::max(pivots.maxCoeff(), constantPivot_))
        {
            // Column r of L⁻¹ for a varying row r: x2 = S⁻¹e_a on the free columns, x1 = −C1⁻¹C2 x2.
            const int constant = size_ - static_cast<int>(varyingRows_.size());
            for (int r : derivativeRows_)
            {
                lu_.solveUnit(varyingIndex_[static_cast<std::size_t>(r)], unit_);
                auto column = adjugate_.col(r);
                for (int b = 0; b < unit_.size(); ++b)
                    column[columns_[static_cast<std::size_t>(constant + b)]] = det_ * unit_[b];
                for (int k = 0; k < constant; ++k)
                    column[columns_[static_cast<std::size_t>(k)]] = -det_ * eliminated_.row(k).dot(unit_);
            }
            return;
        }
        if (varyingRows_.empty() && pivots.minCoeff() > 1e-11 * pivots.maxCoeff())
        {
            // Jacobi's formula needs only the columns r of det·L⁻¹ whose row r of L depends on
            // q: one solve of the block against e_r each.
            for (int r : derivativeRows_)
            {
                lu_.solveUnit(r, adjugate_.col(r));
                adjugate_.col(r) *= det_;
            }
            return;
        }
        // Near the singularity locus det·L⁻¹ loses accuracy: adj(UΣVᵀ) = det(U)det(V) V adj(Σ) Uᵀ.
        if (!matrixReady_)
        {
            matrix_ = constantPart_;
            for (std::size_t a = 0; a < varyingRows_.size(); ++a)
                for (int j = 0; j < size_; ++j)
                    matrix_(varyingRows_[a], columns_[static_cast<std::size_t>(j)]) = varying_(static_cast<Eigen::Index>(a), j);
            matrixReady_ = true;
        }
        const Eigen::JacobiSVD<Eigen::MatrixXd> svd(matrix_, Eigen::ComputeFullU | Eigen::ComputeFullV);
        const Eigen::VectorXd &sigma = svd.singularValues();
        Eigen::VectorXd cofactor(size_);
        for (int i = 0; i < size_; ++i)
        {
            double p = 1.0;
            for (int j = 0; j < size_; ++j)
                if (j != i)
                    p *= sigma[j];
            cofactor[i] = p;
        }
        const double sign = svd.matrixU().determinant() * svd.matrixV().determinant();
        adjugate_ = sign * svd.matrixV() * cofactor.asDiagonal() * svd.matrixU().transpose();
    }

    double VelocityDeterminant::value(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        factorise(q);
        return det_;
    }

    double VelocityDeterminant::valueAndGradient(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                 Eigen::Ref<Eigen::VectorXd> gradient) const
    {
        factorise(q);
        gradient.setZero();
        if (size_ == 0)
            return det_;
        adjugate();
        // Jacobi's formula: ∂det/∂q_k = Σ_ij adj(L)_ji ∂L_ij/∂q_k.
        derivativeTape_.evaluate(q.data(), values_.data(), scratch_.data());
        for (std::size_t i = 0; i < derivatives_.size(); ++i)
        {
            const Derivative &d = derivatives_[i];
            gradient[d.variable] += adjugate_(d.column, d.row) * values_[i];
        }
        return det_;
    }
}
