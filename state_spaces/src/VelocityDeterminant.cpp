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
        entryTape_ = solver::ExpressionTape(entries);
        derivativeTape_ = solver::ExpressionTape(derivatives);
        values_.resize(std::max(entries.size(), derivatives.size()));
        scratch_.resize(std::max(entryTape_.scratchSize(), derivativeTape_.scratchSize()));
        matrix_.resize(size_, size_);
        adjugate_.resize(size_, size_);
        lastQ_.resize(variables_);
    }

    void VelocityDeterminant::factorise(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        if (factorised_ && std::memcmp(q.data(), lastQ_.data(), sizeof(double) * variables_) == 0)
            return;
        lastQ_ = q.head(variables_);
        matrix_ = constantPart_;
        entryTape_.evaluate(q.data(), values_.data(), scratch_.data());
        for (std::size_t i = 0; i < entries_.size(); ++i)
            matrix_(entries_[i].row, entries_[i].column) = values_[i];
        if (size_ > 0)
        {
            lu_.compute(matrix_);
            det_ = lu_.determinant();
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
        if (size_ == 1)
        {
            adjugate_(0, 0) = 1.0;
            return;
        }
        // The pivots of the LU say how far L is from singular, for free (an rcond estimate would
        // cost more than the inverse here).
        const auto pivots = lu_.matrixLU().diagonal().cwiseAbs();
        if (pivots.minCoeff() > 1e-11 * pivots.maxCoeff())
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
