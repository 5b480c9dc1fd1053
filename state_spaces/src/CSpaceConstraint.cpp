#include "singularis/state_spaces/CSpaceConstraint.h"

namespace singularis::state_spaces
{
    CSpaceConstraint::CSpaceConstraint(std::shared_ptr<const mechanisms::Formulation> formulation,
                                       const std::vector<solver::Expression> &extraEquations, Avoid watched,
                                       bool simplify)
      : MechanismConstraint(std::move(formulation), extraEquations, watched, {}, 0, false, simplify)
    {
    }

    void CSpaceConstraint::function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const
    {
        configurationFunction(expand(x).data(), out);
    }

    void CSpaceConstraint::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const
    {
        out.setZero();
        configurationJacobian(expand(x).data(), out);
    }

    Eigen::VectorXd CSpaceConstraint::lift(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        return coordinates(q);
    }
}
