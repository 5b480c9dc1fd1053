#include "singularis/state_spaces/MinimumNormProjection.h"

#include <cmath>

#include <Eigen/LU>

namespace singularis::state_spaces
{
    bool projectMinimumNorm(const ompl::base::Constraint &constraint, Eigen::Ref<Eigen::VectorXd> x, Eigen::VectorXd &f,
                            Eigen::MatrixXd &j)
    {
        for (unsigned iteration = 0;; ++iteration)
        {
            constraint.function(x, f);
            const double norm = f.norm();
            if (!std::isfinite(norm))
                return false;
            if (norm <= constraint.getTolerance())
                return true;
            if (iteration == constraint.getMaxIterations())
                return false;
            constraint.jacobian(x, j);
            const Eigen::PartialPivLU<Eigen::MatrixXd> lu(j * j.transpose());
            x -= j.transpose() * lu.solve(f);
        }
    }
}
