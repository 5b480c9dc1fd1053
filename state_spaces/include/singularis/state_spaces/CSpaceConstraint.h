#pragma once

#include "singularis/state_spaces/MechanismConstraint.h"

namespace singularis::state_spaces
{
    /** The configuration space C = {q : Φ(q) = 0} (plus extra equations) as an OMPL constraint:
        planning "without avoidance", the reference of Sect. 5.4 whose shortest paths cross the
        singularity locus. x holds the coordinates of q (MechanismConstraint); D is the variable
        box. The watched determinant is only
        reported (determinant(); 1 when the mechanism lacks the block), never constrained. */
    class CSpaceConstraint final : public MechanismConstraint
    {
    public:
        using ompl::base::Constraint::function;
        using ompl::base::Constraint::jacobian;

        explicit CSpaceConstraint(std::shared_ptr<const mechanisms::Formulation> formulation,
                                  const std::vector<solver::Expression> &extraEquations = {},
                                  Avoid watched = Avoid::Forward, bool simplify = true);

        void function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const override;
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const override;

        /** The coordinates of q. */
        Eigen::VectorXd lift(const Eigen::Ref<const Eigen::VectorXd> &q) const override;
    };
}
