#include "singularis/mechanisms/Hexapod.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

namespace singularis::mechanisms
{
    namespace
    {
        Eigen::Matrix3d rz(double a)
        {
            Eigen::Matrix3d r;
            r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
            return r;
        }
        Eigen::Matrix3d rzPrime(double a)
        {
            Eigen::Matrix3d r;
            r << -std::sin(a), -std::cos(a), 0, std::cos(a), -std::sin(a), 0, 0, 0, 0;
            return r;
        }
        Eigen::Matrix3d ry(double a)
        {
            Eigen::Matrix3d r;
            r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
            return r;
        }
        Eigen::Matrix3d ryPrime(double a)
        {
            Eigen::Matrix3d r;
            r << -std::sin(a), 0, std::cos(a), 0, 0, 0, -std::cos(a), 0, -std::sin(a);
            return r;
        }
        Eigen::Matrix3d cross(const Eigen::Vector3d &v)
        {
            Eigen::Matrix3d x;
            x << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
            return x;
        }
    }

    double wrapAngle(double a)
    {
        const double r = std::remainder(a, 2.0 * M_PI);  // in [−π, π]
        return r <= -M_PI ? r + 2.0 * M_PI : r;
    }

    Eigen::Matrix3d tiltTorsion(double phi, double theta, double sigma)
    {
        return rz(phi) * ry(theta) * rz(sigma - phi);
    }

    std::array<Eigen::Matrix3d, 3> tiltTorsionDerivatives(double phi, double theta, double sigma)
    {
        const Eigen::Matrix3d a = rz(phi), b = ry(theta), c = rz(sigma - phi);
        return {rzPrime(phi) * b * c - a * b * rzPrime(sigma - phi), a * ryPrime(theta) * c, a * b * rzPrime(sigma - phi)};
    }

    Matrix6d wrenchTransform(const Eigen::Matrix3d &R, const Eigen::Vector3d &origin)
    {
        Matrix6d e = Matrix6d::Zero();
        e.topLeftCorner<3, 3>() = R;
        e.bottomLeftCorner<3, 3>() = cross(origin) * R;
        e.bottomRightCorner<3, 3>() = R;
        return e;
    }

    Matrix6d inverseWrenchTransform(const Eigen::Matrix3d &R, const Eigen::Vector3d &origin)
    {
        Matrix6d e = Matrix6d::Zero();
        e.topLeftCorner<3, 3>() = R.transpose();
        e.bottomLeftCorner<3, 3>() = R.transpose() * cross(origin).transpose();
        e.bottomRightCorner<3, 3>() = R.transpose();
        return e;
    }

    WrenchEllipsoid minkowskiSumBound(const WrenchEllipsoid &a, const WrenchEllipsoid &b)
    {
        if (a.frame != b.frame || (a.frame == WrenchFrame::Com && a.com != b.com))
            throw std::invalid_argument("the two wrench ellipsoids of a Minkowski sum must be written in the same frame");
        const Matrix6d Qa = a.shape.inverse(), Qb = b.shape.inverse();
        const double beta = std::sqrt(Qa.trace() / Qb.trace());
        const Matrix6d Q = (1.0 + 1.0 / beta) * Qa + (1.0 + beta) * Qb;
        WrenchEllipsoid sum = a;
        sum.center = a.center + b.center;
        sum.shape = Q.inverse();
        sum.shape = 0.5 * (sum.shape + sum.shape.transpose());  // exactly symmetric for the LLT of its users
        return sum;
    }

    void Hexapod::wrenchFrame(const Eigen::Vector3d &p, const Eigen::Matrix3d &R, Eigen::Matrix3d &frameR,
                              Eigen::Vector3d &frameOrigin) const
    {
        switch (wrench.frame)
        {
            case WrenchFrame::Base:
                frameR.setIdentity();
                frameOrigin.setZero();
                break;
            case WrenchFrame::Platform:
                frameR = R;
                frameOrigin = p;
                break;
            case WrenchFrame::Com:
                frameR.setIdentity();
                frameOrigin = p + R * wrench.com;  // (x, y, z) = p + R g (6.21)
                break;
        }
    }

    Vector6d Hexapod::baseWrenchCenter(const Vector6d &pose) const
    {
        Eigen::Matrix3d Rk;
        Eigen::Vector3d ok;
        wrenchFrame(pose.head<3>(), tiltTorsion(pose[3], pose[4], pose[5]), Rk, ok);
        return wrenchTransform(Rk, ok) * wrench.center;  // (6.21): w¹ = e_1k w^k
    }

    Matrix6d Hexapod::baseWrenchShape(const Vector6d &pose) const
    {
        Eigen::Matrix3d Rk;
        Eigen::Vector3d ok;
        wrenchFrame(pose.head<3>(), tiltTorsion(pose[3], pose[4], pose[5]), Rk, ok);
        const Matrix6d e = inverseWrenchTransform(Rk, ok);
        return e.transpose() * wrench.shape * e;  // (6.22): E_1 = e_k1ᵀ E_k e_k1
    }

    Eigen::Matrix<double, 3, 6> Hexapod::legVectors(const Vector6d &pose) const
    {
        const Eigen::Matrix3d R = tiltTorsion(pose[3], pose[4], pose[5]);
        Eigen::Matrix<double, 3, 6> d;
        for (int i = 0; i < 6; ++i)
            d.col(i) = pose.head<3>() + R * platform[i] - base[i];  // (6.1)
        return d;
    }

    Matrix6d Hexapod::jacobian(const Vector6d &pose) const
    {
        const Eigen::Matrix3d R = tiltTorsion(pose[3], pose[4], pose[5]);
        const Eigen::Matrix<double, 3, 6> d = legVectors(pose);
        Matrix6d J;
        for (int i = 0; i < 6; ++i)
        {
            const Eigen::Vector3d u = d.col(i).normalized();
            J.col(i).head<3>() = u;
            J.col(i).tail<3>() = (pose.head<3>() + R * platform[i]).cross(u);
        }
        return J;
    }
}
