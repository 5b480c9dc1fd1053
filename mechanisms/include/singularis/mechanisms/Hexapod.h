#pragma once

#include <array>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "singularis/solver/Interval.h"

namespace singularis::mechanisms
{
    using Vector6d = Eigen::Matrix<double, 6, 1>;
    using Matrix6d = Eigen::Matrix<double, 6, 6>;

    /** The names of the pose coordinates p, (φ, θ, σ) (Sect. 6.4) in files and path states. */
    inline const std::array<std::string, 6> kPoseCoordinateNames = {"x", "y", "z", "phi", "theta", "sigma"};

    /** The angle a + 2πk in (−π, π]. */
    double wrapAngle(double a);

    /** Tilt-and-torsion orientation R = Rz(φ) Ry(θ) Rz(σ − φ) (Sect. 6.4, formula of 4.5.3): the
        third column (cφ sθ, sφ sθ, cθ) is the platform axis, of azimuth φ and tilt θ. */
    Eigen::Matrix3d tiltTorsion(double phi, double theta, double sigma);

    /** ∂R/∂φ, ∂R/∂θ, ∂R/∂σ of tiltTorsion(). */
    std::array<Eigen::Matrix3d, 3> tiltTorsionDerivatives(double phi, double theta, double sigma);

    /** e_ij of (6.21): maps a wrench (f; m) in frame F_j (moments about its origin) to frame F_i,
        where F_j has orientation R = R_ij and origin `origin` = (x, y, z) in F_i:
        e_ij = [R 0; X R  R] with X the cross-product matrix of the origin. */
    Matrix6d wrenchTransform(const Eigen::Matrix3d &R, const Eigen::Vector3d &origin);

    /** e_ji = e_ij⁻¹ = [Rᵀ 0; Rᵀ Xᵀ  Rᵀ] (6.22). */
    Matrix6d inverseWrenchTransform(const Eigen::Matrix3d &R, const Eigen::Vector3d &origin);

    /** Where the wrench ellipsoid of a hexapod is written: F1 (moments about O), F2 (about P, in
        platform axes) or F3 (parallel to F1, at the centre of mass G). */
    enum class WrenchFrame
    {
        Base,
        Platform,
        Com
    };

    /** The uncertainty set K = {w : (w − w0)ᵀ E (w − w0) ≤ 1} of the external platform wrench
        (Sect. 6.1), in ray coordinates (f; m) of `frame`. */
    struct WrenchEllipsoid
    {
        Vector6d center = Vector6d::Zero();  ///< w0
        Matrix6d shape = Matrix6d::Identity();  ///< E, symmetric positive definite
        WrenchFrame frame = WrenchFrame::Base;
        Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< g, the centre of mass G in F2 (frame Com)
    };

    /** The minimum-trace ellipsoid containing the Minkowski sum K_a ⊕ K_b (Sect. 6.5, contact):
        centre w_a + w_b and, with Q = E⁻¹ and β = sqrt(tr Q_a / tr Q_b),
        Q = (1 + 1/β) Q_a + (1 + β) Q_b, E = Q⁻¹ (tr Q = (sqrt tr Q_a + sqrt tr Q_b)²). The bound
        is not invariant under the pose-dependent maps (6.21)–(6.22), so both ellipsoids must be
        written in the same frame (and `com`); it is then constant there. Throws
        std::invalid_argument when the frames differ. */
    WrenchEllipsoid minkowskiSumBound(const WrenchEllipsoid &a, const WrenchEllipsoid &b);

    /** A hexapod of Sect. 6.1: six legs from a_i (base frame F1) to b_i (platform frame F2), cables
        or rigid UPS legs, with length and force limits and the wrench ellipsoid the legs must
        balance. A positive force f_i pulls B_i towards A_i (a cable's tension; for rigid legs,
        negative forces push). Poses are
        u = (x, y, z, φ, θ, σ): the origin P of F2 in F1 and tilt-and-torsion angles. */
    struct Hexapod
    {
        enum class Legs
        {
            Cable,
            Rigid
        };

        Legs legs = Legs::Cable;
        std::string units = "mm";  ///< of lengths; forces are in N, moments in N·units
        std::array<Eigen::Vector3d, 6> base;      ///< a_i in F1
        std::array<Eigen::Vector3d, 6> platform;  ///< b_i in F2
        std::array<solver::Interval, 6> lengthLimits;  ///< (d_i⁻, d_i⁺) (6.3)
        std::array<solver::Interval, 6> forceLimits;   ///< (f_i⁻, f_i⁺)
        WrenchEllipsoid wrench;  ///< K; with a contact wrench, minkowskiSumBound(load, contact)

        /** The frame of the wrench at pose (p, R): its orientation and origin in F1. */
        void wrenchFrame(const Eigen::Vector3d &p, const Eigen::Matrix3d &R, Eigen::Matrix3d &frameR,
                         Eigen::Vector3d &frameOrigin) const;

        /** w0 in F1 at the pose, by (6.21). */
        Vector6d baseWrenchCenter(const Vector6d &pose) const;
        /** E in F1 at the pose, by (6.22). */
        Matrix6d baseWrenchShape(const Vector6d &pose) const;

        /** The leg vectors dvec_i = p + R b_i − a_i (6.1), as columns. */
        Eigen::Matrix<double, 3, 6> legVectors(const Vector6d &pose) const;

        /** J in F1: column i is the unit line of leg i, (u_i; (p + R b_i) × u_i) with
            u_i = dvec_i/‖dvec_i‖ from A_i to B_i. The legs balance an external wrench w with
            forces f when J f = w (equilibrium: w + Σ f_i (−u_i; …) = 0, tensions pulling B_i
            towards A_i). */
        Matrix6d jacobian(const Vector6d &pose) const;
    };
}
