#pragma once

#include <Eigen/Core>

#include "singularis/planners/AtlasPlanner.h"

namespace singularis::planners
{
    /** The SO(3) geodesic between the orientations of two points of the navigation manifold
        (Sect. 6.4, rotation-only slices): ‖log(R_jᵀ R_k)‖ = arccos((tr(R_jᵀ R_k) − 1)/2), with
        R the tilt-and-torsion rotation of x[3..5]. */
    double so3GeodesicCost(const Eigen::VectorXd &xj, const Eigen::VectorXd &xk);

    /** The great-circle arc (6.20) C_ST = r_s · atan2(‖n_i × n_j‖, n_i · n_j) between the radial
        unit vectors n = (p − r_c)/‖p − r_c‖ of the positions p = x[0..2]. */
    TransitionCost sphereArcCost(const Eigen::Vector3d &centre, double radius);
}
