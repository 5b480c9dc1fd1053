#pragma once

#include <Eigen/Core>
#include <ompl/base/Constraint.h>

namespace singularis::state_spaces
{
    /** Projects x onto {F = 0} of `constraint` by Newton with minimum-norm steps
        x ← x − F_xᵀ (F_x F_xᵀ)⁻¹ F, to its tolerance within its maximum number of iterations.
        `f` (co-dimension) and `j` (co-dimension × ambient dimension) are scratch memory. False when
        it does not converge or F is not finite. */
    bool projectMinimumNorm(const ompl::base::Constraint &constraint, Eigen::Ref<Eigen::VectorXd> x, Eigen::VectorXd &f,
                            Eigen::MatrixXd &j);
}
