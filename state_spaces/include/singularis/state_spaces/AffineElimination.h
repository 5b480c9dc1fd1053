#pragma once

#include <vector>

#include "singularis/solver/Expression.h"

namespace singularis::state_spaces
{
    /** The CuikSuite's simplification of a system of equations before it builds an atlas (its
        SIMPLIFICATION_LEVEL 2, the default): an affine equation in one variable, a·q_v = c, fixes
        q_v; an affine equation in two variables with a unit coefficient, q_v + a·q_u = c, gives
        q_v = c − a·q_u. Each such equation takes one variable and itself out of the system. The
        equations are read in order, each after the substitutions of the earlier ones, so chains
        (q_1 = q_2, q_2 = q_3 + 1) resolve; when both coefficients are ±1 the variable of higher
        index goes.

        What remains are the coordinates (the kept variables, in their order) and the kept
        equations. Every variable is q_v = offset + factor·x[coordinate] (coordinate −1: a
        constant), so the map from coordinates to configurations is affine and exact: the
        eliminated equations hold at every expanded point, up to rounding. Without
        simplification every variable is its own coordinate and every equation is kept. */
    class AffineElimination
    {
    public:
        struct Substitution
        {
            int coordinate;  ///< index in x, or −1 for a constant variable
            double factor;
            double offset;
        };

        AffineElimination(const std::vector<solver::Expression> &equations, int variables, bool simplify);

        int variables() const
        {
            return static_cast<int>(substitutions_.size());
        }
        int coordinates() const
        {
            return static_cast<int>(kept_.size());
        }
        /** The variable of each coordinate. */
        const std::vector<int> &keptVariables() const
        {
            return kept_;
        }
        const std::vector<int> &keptEquations() const
        {
            return keptEquations_;
        }
        const std::vector<int> &eliminatedEquations() const
        {
            return eliminatedEquations_;
        }
        const Substitution &substitution(int variable) const
        {
            return substitutions_[variable];
        }

        /** q from the coordinates x (x has at least coordinates() entries). */
        void expand(const double *x, double *q) const;
        /** The coordinates of q. */
        void restrict(const double *q, double *x) const;

    private:
        std::vector<Substitution> substitutions_;
        std::vector<int> kept_;
        std::vector<int> keptEquations_;
        std::vector<int> eliminatedEquations_;
    };
}
