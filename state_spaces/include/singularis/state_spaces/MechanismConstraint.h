#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>
#include <ompl/base/Constraint.h>
#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "singularis/mechanisms/Formulation.h"
#include "singularis/solver/ExpressionTape.h"
#include "singularis/state_spaces/VelocityDeterminant.h"

namespace singularis::state_spaces
{
    /** Which singularities a planner keeps away from (Sect. 5.2): forward ones, det(L_y) ≠ 0 (5.1);
        inverse ones, det(L_z) ≠ 0; or both, det(L_y)·det(L_z) ≠ 0. */
    enum class Avoid
    {
        Forward,
        Inverse,
        Both
    };

    /** "forward", "inverse", "both". */
    std::string toString(Avoid avoid);
    /** The inverse of toString(); std::nullopt for anything else. */
    std::optional<Avoid> parseAvoid(const std::string &text);

    /** An OMPL constraint whose ambient space holds a mechanism configuration q first (Φ(q) = 0 of
        a Formulation, plus optional extra equations such as a fixed output coordinate), maybe
        followed by auxiliary coordinates.

        It carries the domain D of Sect. 5.2, a box: the variable ranges of q times the ranges of
        the auxiliary coordinates, widened by a relative 1e-9 so that configurations on a range
        end (c = 1 for a zero angle) are inside. It also evaluates the watched determinant
        (det L_y, det L_z or their product) at any q, on or off the manifold. Evaluation reuses
        scratch memory: not thread-safe, use one constraint per planning thread.

        The projection tolerance defaults to 1e-10 (OMPL's is 1e-4), so that paths satisfy Φ to
        near machine precision. */
    class MechanismConstraint : public ompl::base::Constraint
    {
    public:
        const mechanisms::Formulation &formulation() const
        {
            return *formulation_;
        }
        const std::shared_ptr<const mechanisms::Formulation> &formulationPtr() const
        {
            return formulation_;
        }

        /** Number of configuration variables q (the first entries of x). */
        int configurationDimension() const
        {
            return variables_;
        }
        /** Equations of q: Φ, then the extra ones. */
        int configurationEquations() const
        {
            return static_cast<int>(equations_.size());
        }

        using ompl::base::Constraint::project;
        /** Newton with minimum-norm steps Δ = F_xᵀ(F_x F_xᵀ)⁻¹F until ‖F‖ ≤ tolerance. Replaces
            OMPL's default, whose JacobiSVD solve without U and V fails Eigen 3.4's assertion in
            Debian's libompl. */
        bool project(Eigen::Ref<Eigen::VectorXd> x) const override;

        /** The ambient point x of a configuration q on C (with its auxiliary coordinates). */
        virtual Eigen::VectorXd lift(const Eigen::Ref<const Eigen::VectorXd> &q) const = 0;

        Avoid watched() const
        {
            return watched_;
        }
        /** The watched determinant at q: det L_y, det L_z or their product (1 when the mechanism
            has neither block). */
        double determinant(const Eigen::Ref<const Eigen::VectorXd> &q) const;

        /** The domain D (with the widening described above). */
        const ompl::base::RealVectorBounds &bounds() const
        {
            return bounds_;
        }
        bool inDomain(const Eigen::Ref<const Eigen::VectorXd> &x) const;

        /** A RealVectorStateSpace over D, the ambient space for OMPL's constrained state spaces. */
        std::shared_ptr<ompl::base::RealVectorStateSpace> createAmbientSpace() const;

    protected:
        /** `auxiliary` coordinates with the given ranges follow q; `auxiliaryEquations` rows follow
            the configuration equations. When `required`, throws std::invalid_argument if the
            watched block of L is missing (e.g. forward singularities of a mechanism without
            inputs); otherwise a missing block is left out of determinant(). */
        MechanismConstraint(std::shared_ptr<const mechanisms::Formulation> formulation,
                            const std::vector<solver::Expression> &extraEquations, Avoid watched,
                            const std::vector<std::pair<double, double>> &auxiliary, int auxiliaryEquations,
                            bool required);

        /** Φ and the extra equations at x into out[0 .. configurationEquations()). */
        void configurationFunction(const double *x, Eigen::Ref<Eigen::VectorXd> out) const;
        /** Their Jacobian with respect to q into the top-left block of `out`, which the caller has
            zeroed. */
        void configurationJacobian(const double *x, Eigen::Ref<Eigen::MatrixXd> out) const;
        /** The watched determinant and its gradient with respect to q. */
        double determinantAndGradient(const Eigen::Ref<const Eigen::VectorXd> &q,
                                      Eigen::Ref<Eigen::VectorXd> gradient) const;

    private:
        struct JacobianEntry
        {
            int row;
            int column;
        };

        std::shared_ptr<const mechanisms::Formulation> formulation_;
        int variables_;
        std::vector<solver::Expression> equations_;
        std::vector<JacobianEntry> jacobian_;   ///< in the order of jacobianTape_
        solver::ExpressionTape equationTape_;
        solver::ExpressionTape jacobianTape_;
        mutable std::vector<double> jacobianValues_;
        mutable std::vector<double> tapeScratch_;
        Avoid watched_;
        std::optional<VelocityDeterminant> forward_;
        std::optional<VelocityDeterminant> inverse_;
        ompl::base::RealVectorBounds bounds_;
        mutable Eigen::VectorXd gradientScratch_;
        mutable Eigen::VectorXd projectF_;
        mutable Eigen::MatrixXd projectJ_;
    };
}
