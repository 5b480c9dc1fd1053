#pragma once

#include <cstddef>
#include <vector>

#include "singularis/solver/BoxSet.h"
#include "singularis/solver/System.h"

namespace singularis::solver
{
    /** \brief Elimination of the variables defined by affine equations, before branch and prune.

        The book notes (end of Sect. 3.2) that the formulation "can be usually simplified by
        eliminating some of the variables and equations involved"; the CuikSuite does it for its
        linear equations x = a·y + b. Here every equation of degree 1 that has (after the earlier
        eliminations are substituted) one or two variables, e.g. q1 − p = 0 of a leg vector or
        the velocity row m_q1 − m_p = 0 it gives, defines the one with the larger coefficient
        (ties: the wider range): x_k = c·x_j + d with |c| ≤ 1, so its side is at most x_j's. An
        auxiliary variable (Variable::auxiliary) is eliminated before any other, so a variable
        that counts in the box size is only ever defined through variables that count too. The
        rows are swept until none of them qualifies. Rows of three or more variables stay: the
        linear relaxation of x_k² over its own range is tighter than that of a combination of
        several variables' squares and products.

        The reduced system keeps the other variables, with their ranges, in their order; its
        equations are the remaining ones with every x_k substituted; its inequalities are the
        system's, substituted, plus lo_k ≤ x_k ≤ hi_k where the definition can leave the range.
        Nothing is lost: the reduced system's solutions map one to one onto the system's. A row
        whose coefficients cancel to below 1e-12 of its own scale is redundant and is dropped when
        its constant cancels too (otherwise it is kept, and the system has no solution).
        Coefficients are rounded to nearest once, as the system's own constants were when read. */
    class AffineElimination
    {
    public:
        explicit AffineElimination(const System &system);

        /** Number of eliminated variables (0: the reduced system is the system itself). */
        std::size_t numEliminated() const
        {
            return definitions_.size();
        }

        /** Index in the system of each variable of the reduced system. */
        const std::vector<int> &keptVariables() const
        {
            return kept_;
        }

        const System &reduced() const
        {
            return reduced_;
        }

        /** The box of the system that encloses every solution in \e reducedBox: the kept variables
            as given, each eliminated one the outward-rounded interval of its definition,
            intersected with its range. */
        Box expand(const Box &reducedBox) const;

        /** The widest side of expand(\e reducedBox) among the eliminated variables that are not
            auxiliary (0 when none), and in \e contributor the reduced variable j with the largest
            |c_j|·w_j in it. */
        double widestEliminatedSide(const Box &reducedBox, int &contributor) const;

    private:
        /** x_variable = Σ coefficients[k]·y[kept[k]] + constant, over reduced indices. */
        struct Definition
        {
            int variable;
            std::vector<int> kept;
            std::vector<double> coefficients;
            double constant;
        };

        Interval evaluate(const Definition &d, const Box &reducedBox) const;

        const System &system_;
        std::vector<int> kept_;
        std::vector<Definition> definitions_;
        System reduced_;
    };
}
