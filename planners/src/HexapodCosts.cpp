#include "singularis/planners/HexapodCosts.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "singularis/mechanisms/Hexapod.h"

namespace singularis::planners
{
    double so3GeodesicCost(const Eigen::VectorXd &xj, const Eigen::VectorXd &xk)
    {
        const Eigen::Matrix3d Rj = mechanisms::tiltTorsion(xj[3], xj[4], xj[5]);
        const Eigen::Matrix3d Rk = mechanisms::tiltTorsion(xk[3], xk[4], xk[5]);
        return std::acos(std::clamp(((Rj.transpose() * Rk).trace() - 1.0) / 2.0, -1.0, 1.0));
    }

    TransitionCost sphereArcCost(const Eigen::Vector3d &centre, double radius)
    {
        return [centre, radius](const Eigen::VectorXd &xi, const Eigen::VectorXd &xj) {
            const Eigen::Vector3d ni = (xi.head<3>() - centre).normalized(), nj = (xj.head<3>() - centre).normalized();
            return radius * std::atan2(ni.cross(nj).norm(), ni.dot(nj));  // Eq. (6.20)
        };
    }
}
