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
#include "singularis/state_spaces/AffineElimination.h"
#include "singularis/state_spaces/MinimumNormConstraint.h"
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

    /** An OMPL constraint on a mechanism configuration q (Φ(q) = 0 of a Formulation, plus optional
        extra equations such as a fixed output coordinate), maybe with auxiliary coordinates.

        The ambient point x holds the coordinates of q first, then the auxiliary coordinates.
        With simplification (the default, as in the CuikSuite) the coordinates are the variables
        left by the AffineElimination of the equations: aliases such as q1x = px of a leg vector
        and a platform point, or w = (−u_y, u_x) of a rotation, are taken out, which makes the
        Newton systems smaller and measures chart radii and path lengths once per degree of
        freedom of such a pair instead of twice. Everything about q (Φ, the determinant,
        collisions, output) is evaluated on the expanded configuration(x). Without
        simplification x starts with q itself.

        It carries the domain D of Sect. 5.2, a box: the variable ranges of q (eliminated
        variables included, through configuration(x)) times the ranges of the auxiliary
        coordinates, widened by a relative 1e-9 so that configurations on a range end (c = 1 for
        a zero angle) are inside. It also evaluates the watched determinant (det L_y, det L_z or
        their product) at any q, on or off the manifold. Evaluation reuses scratch memory: not
        thread-safe, use one constraint per planning thread.

        The projection tolerance defaults to 1e-10 (OMPL's is 1e-4), so that paths satisfy Φ to
        near machine precision. */
    class MechanismConstraint : public MinimumNormConstraint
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

        /** Number of configuration variables q. */
        int configurationDimension() const
        {
            return variables_;
        }
        /** Equations of q: Φ, then the extra ones, eliminated ones included. */
        int configurationEquations() const
        {
            return static_cast<int>(equations_.size());
        }
        /** Number of coordinates of q in x: the index of the first auxiliary coordinate. */
        int coordinateDimension() const
        {
            return elimination_.coordinates();
        }
        /** Rows of F that are equations of q: the index of the first auxiliary equation. */
        int coordinateEquations() const
        {
            return static_cast<int>(elimination_.keptEquations().size());
        }
        const AffineElimination &elimination() const
        {
            return elimination_;
        }

        /** The configuration q of an ambient point x. */
        Eigen::VectorXd configuration(const Eigen::Ref<const Eigen::VectorXd> &x) const;
        /** (q, auxiliary coordinates): x with its eliminated variables put back, the ambient point
            of the unsimplified constraint. */
        Eigen::VectorXd expandedState(const Eigen::Ref<const Eigen::VectorXd> &x) const;
        /** The largest |equation| at x: F(x) and the eliminated equations at configuration(x). */
        double residual(const Eigen::Ref<const Eigen::VectorXd> &x) const;

        /** The ambient point x of a configuration q on C (its coordinates, then its auxiliary
            coordinates). */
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
        /** `auxiliary` coordinates with the given ranges follow the coordinates of q;
            `auxiliaryEquations` rows follow the kept configuration equations. `simplify`
            eliminates variables by AffineElimination. When `required`, throws
            std::invalid_argument if the watched block of L is missing (e.g. forward singularities
            of a mechanism without inputs); otherwise a missing block is left out of
            determinant(). */
        MechanismConstraint(std::shared_ptr<const mechanisms::Formulation> formulation,
                            const std::vector<solver::Expression> &extraEquations, Avoid watched,
                            const std::vector<std::pair<double, double>> &auxiliary, int auxiliaryEquations,
                            bool required, bool simplify);

        /** configuration(x) without a copy: x's head when nothing was eliminated, otherwise
            scratch memory valid until the next call. */
        Eigen::Map<const Eigen::VectorXd> expand(const Eigen::Ref<const Eigen::VectorXd> &x) const;
        /** The coordinates of q, the head of lift(q). */
        Eigen::VectorXd coordinates(const Eigen::Ref<const Eigen::VectorXd> &q) const;
        /** The kept equations at the configuration q into out[0 .. coordinateEquations()). */
        void configurationFunction(const double *q, Eigen::Ref<Eigen::VectorXd> out) const;
        /** Their Jacobian with respect to the coordinates, at the configuration q, into the
            top-left block of `out`, which the caller has zeroed. */
        void configurationJacobian(const double *q, Eigen::Ref<Eigen::MatrixXd> out) const;
        /** The watched determinant and its gradient with respect to the coordinates. */
        double determinantAndGradient(const Eigen::Ref<const Eigen::VectorXd> &q,
                                      Eigen::Ref<Eigen::VectorXd> gradient) const;

    private:
        struct JacobianEntry
        {
            int row;
            int column;     ///< a coordinate
            double factor;  ///< ∂q_v/∂x_column
        };

        MechanismConstraint(std::shared_ptr<const mechanisms::Formulation> formulation,
                            std::vector<solver::Expression> equations, Avoid watched,
                            const std::vector<std::pair<double, double>> &auxiliary, int auxiliaryEquations,
                            bool required, AffineElimination elimination);

        std::shared_ptr<const mechanisms::Formulation> formulation_;
        int variables_;
        std::vector<solver::Expression> equations_;
        AffineElimination elimination_;
        std::vector<JacobianEntry> jacobian_;   ///< in the order of jacobianTape_
        solver::ExpressionTape equationTape_;   ///< the kept equations
        solver::ExpressionTape eliminatedTape_;  ///< the eliminated ones, for residual()
        solver::ExpressionTape jacobianTape_;
        mutable std::vector<double> jacobianValues_;
        mutable std::vector<double> tapeScratch_;
        Avoid watched_;
        std::optional<VelocityDeterminant> forward_;
        std::optional<VelocityDeterminant> inverse_;
        ompl::base::RealVectorBounds bounds_;
        std::vector<double> variableLow_, variableHigh_;  ///< the widened ranges of all of q
        mutable Eigen::VectorXd configuration_;
        mutable Eigen::VectorXd fullGradient_;
        mutable Eigen::VectorXd gradientScratch_;
    };
}
