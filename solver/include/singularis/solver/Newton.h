#pragma once

#include <Eigen/Core>

#include "singularis/solver/System.h"

namespace singularis::solver
{
    struct NewtonOptions
    {
        double tolerance = 1e-13;  ///< stop iterating when max |f_i| ≤ tolerance
        double acceptance = 1e-10; ///< converged when the final max |f_i| ≤ acceptance
        int maxIterations = 60;
        /** Cap on each step, as a fraction of every variable's range width: keeps the iterate
            near the seed and out of far branches. */
        double maxStepFraction = 0.25;
    };

    struct NewtonResult
    {
        bool converged = false;
        int iterations = 0;
        double residual = 0.0;  ///< max |f_i| at the returned point
    };

    /** Newton–Raphson with minimum-norm steps Δ = −J⁺ f.

        For an underdetermined system (a C-space, Sect. 4.4.3) the minimum-norm step projects the
        seed onto {f = 0} near the seed; for an overdetermined one it is the Gauss–Newton step, so
        the iterate converges to a least-squares point. A step that does not decrease ‖f‖ is halved
        (at most 8 times). `x` is updated in place. */
    NewtonResult newtonSolve(const System &system, Eigen::VectorXd &x, const NewtonOptions &options = {});
}
