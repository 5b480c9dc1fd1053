#pragma once

#include <string>
#include <vector>

#include "singularis/solver/BoxSet.h"
#include "singularis/solver/Expression.h"
#include "singularis/solver/System.h"

namespace singularis::solver
{
    /** \brief An auxiliary variable w of the quadratic form and the relation that defines it.

        Square and Bilinear are the variables p_k and b_k of (3.18)–(3.19); monomials of higher
        degree are products of two lower-degree factors, so their definitions are Square or
        Bilinear too. Sin, Cos, Sqrt and Reciprocal stand for the non-polynomial subexpressions:
        their relations get no linear relaxation and are enforced by the interval contractor
        (HC4) only. A Linear variable names the argument of such a function when it is not a
        single variable; its defining relation is a row of Λ. */
    struct AuxiliaryVariable
    {
        enum class Kind
        {
            Square,     ///< w = x²  (first = x)
            Bilinear,   ///< w = x·y (first = x < second = y)
            Linear,     ///< w = a linear form of Λ (first, second unused)
            Sin,        ///< w = sin x (first = x)
            Cos,        ///< w = cos x (first = x)
            Sqrt,       ///< w = √x    (first = x)
            Reciprocal  ///< w = 1/x   (first = x)
        };

        Kind kind = Kind::Linear;
        int first = -1;   ///< extended index of the first operand
        int second = -1;  ///< extended index of the second operand (Bilinear)
        Expression definition;  ///< w as an expression of the original variables
        std::string name;
    };

    /** \brief Σ coefficients[k]·x[variables[k]] + constant over the extended variables. */
    struct LinearForm
    {
        std::vector<int> variables;
        std::vector<double> coefficients;
        double constant = 0.0;

        double evaluate(const double *x) const;
    };

    /** \brief The simple quadratic form (3.20) of a System: Λ(x) = 0 and Q(x) = 0.

        Every equation f = 0 and inequality g ≥ 0 of the system is expanded into a sparse
        polynomial over the extended variables x = (original variables, auxiliaries), then
        linearised: each monomial of degree ≥ 2 is replaced by one auxiliary variable, shared by
        all equations in which it recurs. A square x² gets p = x² (3.18), a bilinear term x·y gets
        b = x·y (3.19); a monomial of degree d ≥ 3 is the product of two factors of lower degree
        (the square of its "half" when every exponent is even, otherwise a factor already present
        when there is one, otherwise its first variable times the rest), so each defining relation
        is again quadratic. sin, cos, sqrt and a quotient by a non-constant become auxiliaries
        (Sin, Cos, Sqrt, and Reciprocal for 1/denominator times the numerator).

        Identities implied by those definitions are added to Λ, so that the linear relaxation
        sees them: sin²u + cos²u = 1 when both functions of u occur, w² = u for w = √u, and
        w·x = 1 for w = 1/x.

        Initial bounds of the auxiliaries (Sect. 3.3.2): the interval evaluation of their
        definition over the system's box, intersected with the interval operation on the bounds
        of their operands. */
    class QuadraticForm
    {
    public:
        /** Throws std::invalid_argument on a constant division by zero. */
        explicit QuadraticForm(const System &system);

        const System &system() const
        {
            return system_;
        }

        /** Number of variables of the system (extended indices 0 … n−1 are the same). */
        std::size_t numOriginalVariables() const
        {
            return system_.numVariables();
        }

        /** Number of extended variables: original ones, then the auxiliaries. */
        std::size_t numVariables() const
        {
            return names_.size();
        }

        /** The auxiliaries; auxiliaries()[k] is extended variable numOriginalVariables() + k. */
        const std::vector<AuxiliaryVariable> &auxiliaries() const
        {
            return auxiliaries_;
        }

        /** Names of all extended variables (auxiliaries named after their definition). */
        const std::vector<std::string> &variableNames() const
        {
            return names_;
        }

        /** The initial search box over the extended variables. */
        const Box &initialBox() const
        {
            return box_;
        }

        /** Λ(x) = 0: one linear equation per equation of the system, then the rows defining
            Linear auxiliaries and the implied identities. */
        const std::vector<LinearForm> &equations() const
        {
            return equations_;
        }

        /** For each row of equations(): the index of the system equation it came from, or −1
            for a defining row or an implied identity. */
        const std::vector<int> &equationOrigins() const
        {
            return origins_;
        }

        /** Linear inequalities ≥ 0, one per inequality of the system (in the same order). */
        const std::vector<LinearForm> &inequalities() const
        {
            return inequalities_;
        }

        /** The extended point of \e x (original variables): auxiliaries set to their definitions. */
        std::vector<double> extend(const double *x) const;

    private:
        struct Builder;

        System system_;  ///< a copy (cheap: expressions are shared)
        std::vector<AuxiliaryVariable> auxiliaries_;
        std::vector<std::string> names_;
        Box box_;
        std::vector<LinearForm> equations_;
        std::vector<int> origins_;
        std::vector<LinearForm> inequalities_;
    };
}
