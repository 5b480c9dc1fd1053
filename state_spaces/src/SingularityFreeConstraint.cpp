#include "singularis/state_spaces/SingularityFreeConstraint.h"

#include <cmath>
#include <stdexcept>

namespace singularis::state_spaces
{
    namespace
    {
        double checkedBMax(double bMax)
        {
            if (!(bMax > 0.0) || !std::isfinite(bMax))
                throw std::invalid_argument("b_max must be a positive number");
            return bMax;
        }
    }

    SingularityFreeConstraint::SingularityFreeConstraint(std::shared_ptr<const mechanisms::Formulation> formulation,
                                                         double bMax, Avoid avoid,
                                                         const std::vector<solver::Expression> &extraEquations)
      : MechanismConstraint(std::move(formulation), extraEquations, avoid, {{-checkedBMax(bMax), bMax}}, 1, true)
      , bMax_(bMax)
      , gradient_(configurationDimension())
    {
    }

    void SingularityFreeConstraint::function(const Eigen::Ref<const Eigen::VectorXd> &x,
                                             Eigen::Ref<Eigen::VectorXd> out) const
    {
        const int nq = configurationDimension();
        configurationFunction(x.data(), out);
        // Eq. (5.2): det(L_y(q))·b − 1.
        out[configurationEquations()] = determinant(x.head(nq)) * x[nq] - 1.0;
    }

    void SingularityFreeConstraint::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                             Eigen::Ref<Eigen::MatrixXd> out) const
    {
        const int nq = configurationDimension();
        const int row = configurationEquations();
        out.setZero();
        configurationJacobian(x.data(), out);
        const double det = determinantAndGradient(x.head(nq), gradient_);
        out.row(row).head(nq) = x[nq] * gradient_.transpose();
        out(row, nq) = det;
    }

    Eigen::VectorXd SingularityFreeConstraint::lift(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        const int nq = configurationDimension();
        Eigen::VectorXd x(nq + 1);
        x.head(nq) = q.head(nq);
        x[nq] = 1.0 / determinant(q);
        return x;
    }
}
