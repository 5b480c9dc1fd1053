#include "singularis/state_spaces/MinimumNormConstraint.h"

#include <cmath>
#include <utility>

#include <Eigen/LU>

namespace singularis::state_spaces
{
    MinimumNormConstraint::MinimumNormConstraint(unsigned ambientDimension, unsigned coDimension, double tolerance)
      : ompl::base::Constraint(ambientDimension, coDimension, tolerance), f_(coDimension), j_(coDimension, ambientDimension)
    {
    }

    bool MinimumNormConstraint::project(Eigen::Ref<Eigen::VectorXd> x) const
    {
        for (unsigned iteration = 0;; ++iteration)
        {
            if (stop_ && stop_())
                return false;
            function(x, f_);
            const double norm = f_.norm();
            if (!std::isfinite(norm))
                return false;
            if (norm <= getTolerance())
                return true;
            if (iteration == getMaxIterations())
                return false;
            jacobian(x, j_);
            const Eigen::PartialPivLU<Eigen::MatrixXd> lu(j_ * j_.transpose());
            x -= j_.transpose() * lu.solve(f_);
        }
    }

    void MinimumNormConstraint::setProjectionStop(std::function<bool()> stop)
    {
        stop_ = std::move(stop);
    }
}
