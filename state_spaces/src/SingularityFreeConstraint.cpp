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
                                                         const std::vector<solver::Expression> &extraEquations,
                                                         bool simplify)
      : MechanismConstraint(std::move(formulation), extraEquations, avoid, {{-checkedBMax(bMax), bMax}}, 1, true,
                            simplify)
      , bMax_(bMax)
      , gradient_(coordinateDimension())
    {
    }

    void SingularityFreeConstraint::function(const Eigen::Ref<const Eigen::VectorXd> &x,
                                             Eigen::Ref<Eigen::VectorXd> out) const
    {
        const auto q = expand(x);
        configurationFunction(q.data(), out);
        // Eq. (5.2): det(L_y(q))·b − 1.
        out[coordinateEquations()] = determinant(q) * x[bIndex()] - 1.0;
    }

    void SingularityFreeConstraint::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                             Eigen::Ref<Eigen::MatrixXd> out) const
    {
        const int nc = coordinateDimension();
        const auto q = expand(x);
        out.setZero();
        configurationJacobian(q.data(), out);
        const double det = determinantAndGradient(q, gradient_);
        out.row(coordinateEquations()).head(nc) = x[nc] * gradient_.transpose();
        out(coordinateEquations(), nc) = det;
    }

    Eigen::VectorXd SingularityFreeConstraint::lift(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        const int nc = coordinateDimension();
        Eigen::VectorXd x(nc + 1);
        x.head(nc) = coordinates(q);
        x[nc] = 1.0 / determinant(q);
        return x;
    }
}
