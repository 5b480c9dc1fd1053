#pragma once

#include <functional>

#include <Eigen/Core>
#include <ompl/base/Constraint.h>

namespace singularis::state_spaces
{
    /** An ompl::base::Constraint projected by Newton with minimum-norm steps
        x ← x − F_xᵀ (F_x F_xᵀ)⁻¹ F, to its tolerance within its maximum number of iterations. This
        replaces OMPL's default, whose JacobiSVD solve without U and V fails Eigen 3.4's assertion
        in Debian's libompl.

        Projections can be told to give up (setProjectionStop): OMPL's constrained state spaces walk
        a geodesic projection by projection without looking at the planner's termination condition
        (ConstrainedStateSpace::interpolate walks all the way to the sampled state), so that one
        extension of an OMPL planner in a large ambient space could outlast its time limit by most of
        a minute (RRTConnect, 90-D hexapod spaces). */
    class MinimumNormConstraint : public ompl::base::Constraint
    {
    public:
        MinimumNormConstraint(unsigned ambientDimension, unsigned coDimension, double tolerance);

        using ompl::base::Constraint::project;
        /** False when it does not converge, F is not finite or the projection stop holds. */
        bool project(Eigen::Ref<Eigen::VectorXd> x) const override;

        /** While `stop` returns true, project() fails at once; an empty function never stops it. */
        void setProjectionStop(std::function<bool()> stop);

    private:
        std::function<bool()> stop_;
        mutable Eigen::VectorXd f_;
        mutable Eigen::MatrixXd j_;
    };
}
