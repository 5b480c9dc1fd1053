#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/Constraint.h>
#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "singularis/mechanisms/Hexapod.h"
#include "singularis/solver/Expression.h"
#include "singularis/state_spaces/MinimumNormConstraint.h"

namespace singularis::state_spaces
{
    /** Pose constraints that cut a submanifold of the navigation manifold (Sect. 6.2). */
    struct PoseConstraints
    {
        /** (6.14): pose coordinate k (0..5 = x, y, z, φ, θ, σ) held at a value. */
        std::vector<std::pair<int, double>> fixed;
        /** The free parameters ω of (6.15), with their ranges (part of the domain D). */
        std::vector<std::string> parameterNames;
        std::vector<solver::Interval> parameterRanges;
        /** (6.15): C(p, ψ) − c(ω) = 0, as expressions of variables 0..5 (the pose) and 6 + j (ω_j). */
        std::vector<solver::Expression> equations;
    };

    /** The domain D of the navigation manifold: pose ranges and the clearances that bound the
        slack variables, as b_max does in Sect. 5.2 (the manifold runs off to g, s, t → ∞ at the
        boundary of the feasible set, Fig. 6.5). D also keeps v_ii ≥ 0: the mirrored −v_i solves
        (6.5)–(6.6) too, and with it (6.11)–(6.12) would bound the wrong ends of the force range. */
    struct WrenchFeasibleDomain
    {
        std::array<solver::Interval, 6> pose;  ///< x, y, z, φ, θ, σ
        double lengthMargin = 1.0;   ///< (d − d⁻)(d⁺ − d) ≥ m (Δ − m): g ≤ 1/(m (Δ − m))
        double forceMargin = 0.01;   ///< f0_i ∓ v_ii at least this far inside: s, t ≤ 1/m
    };

    /** The navigation manifold M = {x : F(x) = 0} of (6.13) as an OMPL constraint.

        x = (p, ψ, dvec_1..6, d_1..6, g_1..6, f0, v_1..6, s_1..6, t_1..6, ω) — 90 variables and the
        parameters ω of (6.15) — and F collects (6.1) dvec_i = p + R b_i − a_i, (6.2) d_i² =
        dvec_iᵀdvec_i, (6.10) (d_i − d⁻)(d⁺ − d_i) g_i = 1, (6.4) J f0 = w0, (6.5) v_iᵀ B v_i = 1,
        (6.6) B_{-i} v_i = 0, (6.11) (f0_i − v_ii − f⁻) s_i = 1, (6.12) (f⁺ − f0_i − v_ii) t_i = 1,
        then (6.14) and (6.15): 84 + #fixed + #equations rows (the rows of (6.6) divided by the scale of
        B and those of (6.10) by (Δ_i/2)², which leaves M unchanged and F_x well scaled). J is written in the wrench's own
        frame F_k (column i = (R_kᵀ u_i; R_kᵀ (r_i × u_i)), u_i = dvec_i/d_i, r_i = p + R b_i − o_k),
        which is e_k1 J of F1 by (6.21), so that w0 and E stay constant; B = Jᵀ E J. On M every
        pose is wrench-feasible and det J ≠ 0 (Sect. 6.3). The Jacobian is analytic.

        Evaluation reuses scratch memory: not thread-safe. */
    class WrenchFeasibleConstraint final : public MinimumNormConstraint
    {
    public:
        // Offsets of the blocks of x.
        static constexpr int kP = 0, kPsi = 3, kDvec = 6, kD = 24, kG = 30, kF0 = 36, kV = 42, kS = 78, kT = 84,
                             kOmega = 90;

        WrenchFeasibleConstraint(mechanisms::Hexapod hexapod, PoseConstraints pose, WrenchFeasibleDomain domain);

        using ompl::base::Constraint::function;
        using ompl::base::Constraint::jacobian;
        void function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const override;
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const override;

        /** The point of M over a pose and parameters ω, every other variable in closed form
            (v_i = B⁻¹e_i / sqrt((B⁻¹)_ii), Sect. 6.1); std::nullopt when the pose is not
            wrench-feasible (a slack would be negative or infinite). Does not check (6.14)–(6.15). */
        std::optional<Eigen::VectorXd> lift(const mechanisms::Vector6d &pose, const Eigen::VectorXd &omega) const;

        /** The pose (x, y, z, φ, θ, σ) of x. */
        static mechanisms::Vector6d pose(const Eigen::Ref<const Eigen::VectorXd> &x)
        {
            return x.head<6>();
        }

        const mechanisms::Hexapod &hexapod() const
        {
            return hexapod_;
        }
        const PoseConstraints &poseConstraints() const
        {
            return pose_;
        }
        const ompl::base::RealVectorBounds &bounds() const
        {
            return bounds_;
        }
        bool inDomain(const Eigen::Ref<const Eigen::VectorXd> &x) const;
        /** Why x is not in D, naming the first variable out of its range in the file's terms (a
            pose coordinate or parameter, or a leg nearer a length or force limit than the
            margins allow); empty when x ∈ D. */
        std::string domainViolation(const Eigen::Ref<const Eigen::VectorXd> &x) const;
        /** A RealVectorStateSpace over D. */
        std::shared_ptr<ompl::base::RealVectorStateSpace> createAmbientSpace() const;

        /** J in the wrench frame at x (from p, ψ, dvec, d). */
        mechanisms::Matrix6d wrenchJacobian(const Eigen::Ref<const Eigen::VectorXd> &x) const;

    private:
        /** J and, when `derivatives`, ∂J/∂x_k for the 30 variables p, ψ, dvec, d (in that order). */
        void legJacobian(const Eigen::Ref<const Eigen::VectorXd> &x, bool derivatives) const;
        const double *userVariables(const Eigen::Ref<const Eigen::VectorXd> &x) const;
        /** The first variable of x outside D (-1: none). */
        int firstOutsideDomain(const Eigen::Ref<const Eigen::VectorXd> &x) const;

        mechanisms::Hexapod hexapod_;
        PoseConstraints pose_;
        std::vector<std::vector<solver::Expression>> userDerivatives_;  ///< [equation][variable 0..6+k)
        std::array<solver::Interval, 6> poseRanges_;  ///< of D, as given
        ompl::base::RealVectorBounds bounds_;
        mechanisms::Matrix6d Ek_;   ///< E in the wrench frame
        mechanisms::Vector6d w0k_;  ///< w0 in the wrench frame
        double kernelScale_ = 1.0;  ///< factor of the rows (6.6)
        std::array<double, 6> lengthScale_{};  ///< factors of the rows (6.10)

        mutable mechanisms::Matrix6d J_;
        mutable std::array<mechanisms::Matrix6d, 30> dJ_;
        mutable std::vector<double> user_;
    };
}
