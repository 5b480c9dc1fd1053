#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "singularis/solver/Expression.h"
#include "singularis/solver/ExpressionTape.h"
#include "singularis/solver/System.h"

namespace singularis::mechanisms
{
    /** A coordinate users name in files and on the command line: a joint angle or displacement,
        an output coordinate, or (equation form) a variable.

        A `Value` coordinate is the expression `value`; an `Angle` is atan2(sine, cosine); an
        `Orientation` coordinate is one of the tilt-and-torsion angles (φ, θ, σ) of a spatial pose
        output, R = Rz(φ)·Ry(θ)·Rz(σ−φ), read from the output rotation. */
    struct NamedCoordinate
    {
        enum class Type
        {
            Value,
            Angle,
            Orientation
        };
        std::string name;
        Type type = Type::Value;
        solver::Expression value;
        solver::Expression sine;
        solver::Expression cosine;
        int orientationComponent = 0;  ///< 0: φ (azimuth), 1: θ (tilt), 2: σ (torsion)
        bool isOutput = false;
        bool isInput = false;
    };

    /** The velocity equation L(q)·m = 0 (2.2), symbolic in q, with its column blocks
        m = (m_u, m_v, m_p): outputs, inputs, passive rates. */
    struct VelocityEquation
    {
        int rows = 0;
        int cols = 0;
        std::vector<solver::Expression> entries;  ///< row-major rows × cols; call invalidate() after a change
        std::vector<std::string> columnNames;
        std::vector<int> outputColumns;   ///< u
        std::vector<int> inputColumns;    ///< v
        std::vector<int> passiveColumns;  ///< p

        const solver::Expression &at(int r, int c) const
        {
            return entries[static_cast<std::size_t>(r) * cols + c];
        }
        /** L(q), through a tape compiled on first use (thread-safe). */
        Eigen::MatrixXd evaluate(const Eigen::Ref<const Eigen::VectorXd> &q) const;
        void evaluate(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::MatrixXd &L) const;
        void invalidate()
        {
            tape_.reset();
        }
        /** Columns y = (u, p) of L_y and z = (v, p) of L_z, Sect. 2.1. */
        std::vector<int> yColumns() const;
        std::vector<int> zColumns() const;

    private:
        mutable std::shared_ptr<const solver::ExpressionTape> tape_;
    };

    /** Φ(q) = 0 and L(q) of a mechanism (book Sect. 3.2), from either YAML form. */
    class Formulation
    {
    public:
        virtual ~Formulation() = default;

        const std::string &name() const
        {
            return name_;
        }
        /** Φ(q) = 0, including joint limits as equalities (4.13)–(4.14). */
        const solver::System &system() const
        {
            return system_;
        }
        const VelocityEquation &velocity() const
        {
            return velocity_;
        }
        const std::vector<NamedCoordinate> &coordinates() const
        {
            return coordinates_;
        }
        int coordinateIndex(const std::string &name) const;

        /** Names of the inputs (v) and outputs (u) in order; empty when not given. */
        std::vector<std::string> inputNames() const;
        std::vector<std::string> outputNames() const;
        bool hasInputs() const;
        bool hasOutputs() const;
        /** Number of output velocity components m_u (0 when outputs are not given). */
        int outputDimension() const
        {
            return static_cast<int>(velocity_.outputColumns.size());
        }

        /** Value of a named coordinate at q (angles in (−π, π]). */
        double coordinateValue(int index, const Eigen::Ref<const Eigen::VectorXd> &q) const;
        std::map<std::string, double> coordinateValues(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                       bool outputs) const;

        /** Equations that fix the given named coordinates: one per Value/Angle coordinate
            (for an angle sin(θ − θ*) = 0, with the branch θ* chosen by the Newton seed) and three
            for a spatial orientation, which needs φ, θ and σ together. Throws
            std::invalid_argument for unknown names or an incomplete orientation. */
        std::vector<solver::Expression> fixingEquations(const std::map<std::string, double> &values) const;

        /** Inequalities g ≥ 0 that keep the branch of fixingEquations(values) asked for: cos(θ − θ*)
            ≥ 0 for an angle, tr(R*ᵀR) − 1 ≥ 0 for an orientation (no half-turn), so that a solver
            enumerating every solution (a slice of a singularity set) does not return θ* + π too. */
        std::vector<solver::Expression> fixingBranches(const std::map<std::string, double> &values) const;

        /** At a point q where fixingEquations(values) hold: q is on the branch asked for, every
            fixingBranches(values) inequality holds (an angle θ*, not θ* + π; no half-turn). */
        bool onFixedBranch(const std::map<std::string, double> &values, const Eigen::Ref<const Eigen::VectorXd> &q) const;

        /** A point of the variable box built from named coordinates (missing ones take a default),
            used to start Newton; not on C in general. */
        virtual Eigen::VectorXd initialGuess(const std::map<std::string, double> &coordinates) const = 0;

        /** Coordinates, with ranges, whose values generate a configuration guess through
            initialGuess() (random starts); they may include rotation-vector components of
            spherical and universal joints (`J.rx`, `J.ry`, `J.rz`), which are not named coordinates. */
        virtual std::vector<std::pair<std::string, solver::Interval>> generatorCoordinates() const = 0;

        /** Number of independent loops (joint form) or 0. */
        virtual int loopCount() const
        {
            return 0;
        }
        virtual bool isJointForm() const = 0;

        /** Keeps a maximal independent subset of the rows of L, chosen at a regular configuration
            q, so that L is N × (N + n) (needed when loop equations of a spatial mechanism are
            dependent, e.g. a spherical linkage). Returns the number of rows removed. */
        int reduceVelocityRows(const Eigen::Ref<const Eigen::VectorXd> &q);

    protected:
        std::string name_;
        solver::System system_;
        VelocityEquation velocity_;
        std::vector<NamedCoordinate> coordinates_;
        solver::Expression outputRotation_[3][3];  ///< spatial pose output only
    };

    /** Tilt-and-torsion angles (φ, θ, σ) of a rotation, R = Rz(φ) Ry(θ) Rz(σ − φ) (Sect. 4.5.3). */
    Eigen::Vector3d tiltTorsionAngles(const Eigen::Matrix3d &R);
    Eigen::Matrix3d tiltTorsionRotation(double phi, double theta, double sigma);
}
