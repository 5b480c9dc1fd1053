#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>

#include "singularis/solver/Expression.h"
#include "singularis/solver/ExpressionTape.h"
#include "singularis/solver/Interval.h"

namespace singularis::solver
{
    /** A named variable of a system with the range of the initial search box (Sect. 3.3.2). */
    struct Variable
    {
        std::string name;
        Interval range;
        /** Introduced only to write the equations (e.g. r = a × q, a scaled determinant): solved
            for like any other, but branch and prune neither counts its side in the box size σ
            nor bisects it, as for the auxiliaries of the quadratic form (3.18)–(3.20). */
        bool auxiliary = false;
    };

    /** One equation f(x) = 0 of a system, with a label saying where it comes from. */
    struct Equation
    {
        Expression function;
        std::string label;
    };

    /** A description of Φ(x) = 0: named variables with ranges and equations.

        This is the common currency of Singularis (architecture: mechanisms → System → solvers):
        the mechanism formulation of Sect. 3.2 produces one, and singularity or workspace systems
        (2.7), (2.8), (2.12)–(2.17), (4.15) are built by adding variables and equations to it.
        The sparse Jacobian pattern is derived symbolically once, when an equation is added; f and
        the Jacobian are evaluated through ExpressionTape programs compiled on first use (and
        again after the system changes), which share common subexpressions. Evaluation is
        thread-safe. */
    class System
    {
    public:
        /** Adds a variable and returns its index; throws std::invalid_argument on a duplicate
            name or an empty/non-finite range. */
        int addVariable(const std::string &name, Interval range);

        /** Marks variable \e index auxiliary (Variable::auxiliary); throws std::out_of_range. */
        void setAuxiliary(int index, bool auxiliary = true);

        /** Adds an equation f = 0 over the variables added so far. */
        void addEquation(const Expression &function, const std::string &label = {});

        /** Adds an inequality g ≥ 0, e.g. the nonzero conditions (3.21)–(3.22). Solvers that
            enclose solution sets honour them; Newton ignores them. */
        void addInequality(const Expression &function, const std::string &label = {});
        const std::vector<Equation> &inequalities() const
        {
            return inequalities_;
        }

        std::size_t numVariables() const
        {
            return variables_.size();
        }
        std::size_t numEquations() const
        {
            return equations_.size();
        }
        const std::vector<Variable> &variables() const
        {
            return variables_;
        }
        const Variable &variable(int index) const
        {
            return variables_[index];
        }
        const std::vector<Equation> &equations() const
        {
            return equations_;
        }
        std::vector<std::string> variableNames() const;

        /** Index of a variable by name, or -1. */
        int variableIndex(const std::string &name) const;

        /** f(x), one entry per equation. */
        void evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> f) const;
        Eigen::VectorXd evaluate(const Eigen::Ref<const Eigen::VectorXd> &x) const;

        /** Max-norm of f(x). */
        double residual(const Eigen::Ref<const Eigen::VectorXd> &x) const;

        /** The sparse Jacobian Φ_x (rows: equations, columns: variables). */
        Eigen::SparseMatrix<double> jacobian(const Eigen::Ref<const Eigen::VectorXd> &x) const;

        /** The same Jacobian, dense, written into `out` (resized when needed). */
        void denseJacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::MatrixXd &out) const;

        /** Number of structural non-zeros of the Jacobian. */
        std::size_t jacobianNonZeros() const
        {
            return jacobianEntries_.size();
        }

        /** The centre of the variable box, a default starting point. */
        Eigen::VectorXd boxCentre() const;

    private:
        struct Compiled
        {
            ExpressionTape values;
            ExpressionTape jacobian;
        };
        const Compiled &compiled() const;

        struct JacobianEntry
        {
            int row;
            int column;
            Expression derivative;
        };

        std::vector<Variable> variables_;
        std::vector<Equation> equations_;
        std::vector<Equation> inequalities_;
        std::vector<JacobianEntry> jacobianEntries_;
        mutable std::shared_ptr<const Compiled> compiled_;  ///< null until first evaluation
    };
}
