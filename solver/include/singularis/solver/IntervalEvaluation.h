#pragma once

#include "singularis/solver/BoxSet.h"
#include "singularis/solver/Expression.h"

namespace singularis::solver
{
    /** \brief Natural interval extension of \e e over \e box (indexed by variable index): every
        node is replaced by its outward-rounded interval operation (IntervalArithmetic.h), so the
        result encloses {e(x) : x ∈ box}. Used for the initial bounds of the auxiliary variables
        of the quadratic form (Sect. 3.3.2) and by the HC4 contractor.

        A quotient by an interval containing 0 gives [−∞, ∞]; sqrt is evaluated on the part of its
        argument inside its domain, and the result is empty (lo > hi) when there is none. Throws
        std::out_of_range if a variable index is ≥ box.size(). */
    Interval evaluateInterval(const Expression &e, const Box &box);
}
