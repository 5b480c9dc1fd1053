#pragma once

#include "singularis/state_spaces/MechanismConstraint.h"

namespace singularis::state_spaces
{
    /** The singularity-free manifold M of Sect. 5.2 as an OMPL constraint.

        x = (q, b) and F(x) = [Φ(q); det(L_y(q))·b − 1] (5.2)–(5.4) (x holds the coordinates of
        q, MechanismConstraint), so that on M b = 1/det(L_y)
        (5.5) and paths on M never meet a forward singularity; with Avoid::Inverse the last row is
        det(L_z)·b − 1, with Avoid::Both det(L_y)·det(L_z)·b − 1. F_x has full rank on M, which is
        therefore a smooth manifold (Sect. 5.2). The Jacobian is analytic: Φ_q from the symbolic
        derivatives, the last row [b ∇det, det] by Jacobi's formula (VelocityDeterminant).

        The domain D is the variable box of q times |b| ≤ b_max; b_max sets the clearance from
        the singularity locus (|det| ≥ 1/b_max). Works as the constraint of OMPL's
        AtlasStateSpace, ProjectedStateSpace and TangentBundleStateSpace over
        createAmbientSpace(). */
    class SingularityFreeConstraint final : public MechanismConstraint
    {
    public:
        using ompl::base::Constraint::function;
        using ompl::base::Constraint::jacobian;

        SingularityFreeConstraint(std::shared_ptr<const mechanisms::Formulation> formulation, double bMax,
                                  Avoid avoid = Avoid::Forward,
                                  const std::vector<solver::Expression> &extraEquations = {}, bool simplify = true);

        void function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const override;
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const override;

        /** (coordinates of q, 1/det) (5.5). */
        Eigen::VectorXd lift(const Eigen::Ref<const Eigen::VectorXd> &q) const override;

        double bMax() const
        {
            return bMax_;
        }
        /** Index of b in x. */
        int bIndex() const
        {
            return coordinateDimension();
        }

    private:
        double bMax_;
        mutable Eigen::VectorXd gradient_;
    };
}
