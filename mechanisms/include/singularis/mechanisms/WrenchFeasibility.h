#pragma once

#include "singularis/mechanisms/Hexapod.h"

namespace singularis::mechanisms
{
    /** What checkWrenchFeasibility() found at one pose. */
    struct WrenchFeasibilityCheck
    {
        bool lengthsInside = false;  ///< d_i⁻ < d_i < d_i⁺ for every leg (6.3)
        bool forcesInside = false;   ///< every sampled wrench is balanced with f ∈ D
        double detJ = 0.0;           ///< det J in F1
        double minLengthMargin = 0.0;  ///< min over legs of the distance of d_i to its limits (negative: out)
        double minForceMargin = 0.0;   ///< min over samples and legs of the distance of f_i to its limits
        Eigen::Matrix<double, 6, 1> minForces;  ///< per leg, over the samples
        Eigen::Matrix<double, 6, 1> maxForces;

        bool feasible() const
        {
            return lengthsInside && forcesInside;
        }
    };

    /** An independent check of wrench feasibility (Sect. 6.1), for tests and reports, not used by
        the planner: the leg lengths from the pose, then J f = w solved by LU for the centre w0 and
        `samples` wrenches drawn uniformly in direction on the surface of the ellipsoid K, both
        taken to F1 by (6.21)–(6.22) (w = w0 + L⁻ᵀ z, E = L Lᵀ, ‖z‖ = 1). Deterministic for a
        given `seed`. */
    WrenchFeasibilityCheck checkWrenchFeasibility(const Hexapod &hexapod, const Vector6d &pose, int samples = 500,
                                                  unsigned seed = 1);

    /** Which constraint of the wrench-feasible C-space a pose violates (Fig. 6.7). */
    enum class WrenchFeasibilityClass
    {
        Feasible,
        LengthViolated,  ///< a leg length is out of its limits (6.3)
        ForceViolated    ///< lengths inside, but some wrench of K needs forces out of D
    };

    /** The exact classification of a pose: the lengths, then the range of each f_i over the force
        ellipsoid, f0_i ± sqrt((B⁻¹)_ii) with J f0 = w0 and B = Jᵀ E J in F1 (Sect. 6.1). `detJ`
        receives det J in F1. */
    WrenchFeasibilityClass classifyPose(const Hexapod &hexapod, const Vector6d &pose, double &detJ);
}
