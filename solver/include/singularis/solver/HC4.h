#pragma once

#include <vector>

#include "singularis/solver/Contractor.h"
#include "singularis/solver/QuadraticForm.h"

namespace singularis::solver
{
    struct HC4Options
    {
        /** A constraint is revised again when a variable it contains shrinks by more than this
            fraction of its width (IBEX's default ratio). */
        double ratio = 0.01;
        /** Bound on the revisions of one contract() call, in multiples of the number of
            constraints: the fixpoint is only approached, cheaply. */
        int maxRounds = 10;
    };

    /** \brief Forward–backward interval propagation (HC4-revise) over the original expressions.

        The constraints are the equations f = 0 and inequalities g ≥ 0 of the system, the
        definitions of the auxiliaries of the quadratic form (w = x², w = x·y, w = sin x, w = √x,
        w = 1/x, …) and the rows of Λ that define Linear auxiliaries or state implied identities.
        Each constraint is compiled once into a tape (a topologically ordered DAG); a revision
        evaluates it forwards with outward-rounded interval arithmetic, intersects the root with
        its range ({0} or [0, ∞)) and projects back onto every operand. This is the contractor of
        the non-polynomial relations, which have no linear relaxation. Revisions are scheduled by
        a propagation queue (AC3). */
    class HC4 final : public Contractor
    {
    public:
        explicit HC4(const QuadraticForm &form, const HC4Options &options = {});

        std::unique_ptr<ContractorWorkspace> createWorkspace() const override;

        /** Returns Contraction::Empty when some constraint has no solution in the box. */
        Contraction contract(Box &box, ContractorWorkspace &workspace) const override;

        std::size_t numConstraints() const
        {
            return constraints_.size();
        }

    private:
        enum class Op
        {
            Constant,
            Variable,
            Sum,
            Product,
            Quotient,
            Power,
            Negation,
            Sin,
            Cos,
            Sqrt
        };

        struct Node
        {
            Op op;
            int first = 0;      ///< first operand in operands_
            int count = 0;      ///< number of operands
            int index = 0;      ///< variable index (Variable) or exponent (Power)
            double value = 0.0; ///< Constant
        };

        struct Constraint
        {
            int begin = 0;  ///< node range [begin, end); the root is end − 1
            int end = 0;
            Interval range;
            std::vector<int> variables;  ///< Variable nodes of the tape
        };

        struct Workspace;

        static Op toOp(Expression::Kind kind);

        void compile(const Expression &e, Interval range);
        /** HC4-revise of one constraint; false when it is infeasible in the box. */
        bool revise(const Constraint &c, Box &box, Workspace &ws) const;
        bool backward(const Node &node, Workspace &ws) const;

        HC4Options options_;
        std::size_t dimension_;
        std::vector<Node> nodes_;
        std::vector<int> operands_;
        std::vector<Constraint> constraints_;
        std::vector<std::vector<int>> constraintsOf_;  ///< per variable: constraints containing it
        int maxArity_ = 0;
    };
}
