#include "singularis/mechanisms/WrenchFeasibility.h"

#include <limits>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace singularis::mechanisms
{
    WrenchFeasibilityCheck checkWrenchFeasibility(const Hexapod &hexapod, const Vector6d &pose, int samples,
                                                  unsigned seed)
    {
        WrenchFeasibilityCheck c;
        const Eigen::Matrix<double, 3, 6> legs = hexapod.legVectors(pose);
        c.minLengthMargin = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 6; ++i)
        {
            const double d = legs.col(i).norm();
            const solver::Interval &l = hexapod.lengthLimits[i];
            c.minLengthMargin = std::min(c.minLengthMargin, std::min(d - l.lo, l.hi - d));
        }
        c.lengthsInside = c.minLengthMargin > 0.0;

        const Matrix6d J = hexapod.jacobian(pose);
        const Eigen::PartialPivLU<Matrix6d> lu(J);
        c.detJ = lu.determinant();
        const Vector6d w0 = hexapod.baseWrenchCenter(pose);
        const Eigen::LLT<Matrix6d> llt(hexapod.baseWrenchShape(pose));
        c.minForces.setConstant(std::numeric_limits<double>::infinity());
        c.maxForces.setConstant(-std::numeric_limits<double>::infinity());
        std::mt19937 random(seed);
        std::normal_distribution<double> normal;
        for (int k = 0; k <= samples; ++k)
        {
            Vector6d w = w0;
            if (k > 0)
            {
                Vector6d z;
                for (int i = 0; i < 6; ++i)
                    z[i] = normal(random);
                // (w − w0)ᵀ E (w − w0) = zᵀz = 1 with w − w0 = L⁻ᵀ z.
                w += llt.matrixU().solve(z.normalized());
            }
            const Vector6d f = lu.solve(w);
            c.minForces = c.minForces.cwiseMin(f);
            c.maxForces = c.maxForces.cwiseMax(f);
        }
        c.minForceMargin = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 6; ++i)
        {
            const solver::Interval &l = hexapod.forceLimits[i];
            c.minForceMargin = std::min(c.minForceMargin, std::min(c.minForces[i] - l.lo, l.hi - c.maxForces[i]));
        }
        c.forcesInside = std::isfinite(c.minForceMargin) && c.minForceMargin > 0.0 && c.detJ != 0.0;
        return c;
    }

    WrenchFeasibilityClass classifyPose(const Hexapod &hexapod, const Vector6d &pose, double &detJ)
    {
        const Eigen::Matrix<double, 3, 6> legs = hexapod.legVectors(pose);
        const Eigen::PartialPivLU<Matrix6d> lu(hexapod.jacobian(pose));
        detJ = lu.determinant();
        for (int i = 0; i < 6; ++i)
        {
            const double d = legs.col(i).norm();
            if (!(d > hexapod.lengthLimits[i].lo && d < hexapod.lengthLimits[i].hi))
                return WrenchFeasibilityClass::LengthViolated;
        }
        if (detJ == 0.0)
            return WrenchFeasibilityClass::ForceViolated;
        const Vector6d f0 = lu.solve(hexapod.baseWrenchCenter(pose));
        const Matrix6d Jinv = lu.inverse();
        const Matrix6d Binv = Jinv * hexapod.baseWrenchShape(pose).inverse() * Jinv.transpose();
        for (int i = 0; i < 6; ++i)
        {
            const double v = std::sqrt(Binv(i, i));  // (6.8)–(6.9)
            if (!(f0[i] - v > hexapod.forceLimits[i].lo && f0[i] + v < hexapod.forceLimits[i].hi))
                return WrenchFeasibilityClass::ForceViolated;
        }
        return WrenchFeasibilityClass::Feasible;
    }
}
