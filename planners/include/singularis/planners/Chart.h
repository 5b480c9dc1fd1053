#pragma once

#include <vector>

#include <Eigen/Core>

#include "singularis/planners/Polytope.h"

namespace singularis::planners
{
    /** A local parametrisation of M at x_i (Sect. 5.3): the centre, an m×n orthonormal basis Φ_i
        of the tangent space T_{x_i}M (F_x(x_i) Φ_i = 0, Φ_iᵀΦ_i = I), and the domain P_i.
        ψ_i (5.6)–(5.8) needs the constraint and is evaluated by the Atlas; its inverse is the
        orthogonal projection ψ_i⁻¹(x) = Φ_iᵀ(x − x_i). */
    class Chart
    {
    public:
        Chart(Eigen::VectorXd centre, Eigen::MatrixXd basis, double radius, bool inDomain);

        const Eigen::VectorXd &centre() const
        {
            return centre_;
        }
        const Eigen::MatrixXd &basis() const
        {
            return basis_;
        }
        double radius() const
        {
            return radius_;
        }
        const Polytope &domain() const
        {
            return domain_;
        }
        Polytope &domain()
        {
            return domain_;
        }

        /** ψ_i⁻¹(x) = Φ_iᵀ(x − x_i). */
        Eigen::VectorXd psiInverse(const Eigen::Ref<const Eigen::VectorXd> &x) const
        {
            return basis_.transpose() * (x - centre_);
        }
        /** x_i + Φ_i s (5.6): the point of the tangent space with parameters s. */
        Eigen::VectorXd tangentPoint(const Eigen::Ref<const Eigen::VectorXd> &s) const
        {
            return centre_ + basis_ * s;
        }

        /** The centre lies in the domain D; charts outside D are closed (Sect. 5.3). */
        bool inDomain() const
        {
            return inDomain_;
        }
        /** Every vertex of P_i is inside B_i (or blocked), or the centre is outside D. */
        bool closed() const
        {
            return !inDomain_ || domain_.exteriorVertex(radius_) < 0;
        }
        /** Some vertex of P_i is blocked: expansion failed there even with the smallest step. */
        bool frontier() const;

        /** Bytes held by the chart: centre, basis, domain and neighbour list. */
        std::size_t memoryBytes() const;
        const std::vector<int> &neighbours() const
        {
            return neighbours_;
        }
        void addNeighbour(int chart)
        {
            neighbours_.push_back(chart);
        }

    private:
        Eigen::VectorXd centre_;
        Eigen::MatrixXd basis_;
        double radius_;
        bool inDomain_;
        Polytope domain_;
        std::vector<int> neighbours_;
    };
}
