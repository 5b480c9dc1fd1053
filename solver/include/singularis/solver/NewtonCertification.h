#pragma once

#include "singularis/solver/BoxSet.h"
#include "singularis/solver/Newton.h"
#include "singularis/solver/System.h"

namespace singularis::solver
{
    /** \brief True when the minimum-norm Newton iteration (Newton.h) started at the centre of
        \e box converges on the equations of \e system to a point inside \e box (up to a relative
        1e-12, the accuracy of the iterate, as a side of a solution box may be degenerate).

        For a square system with a regular root this singles out the boxes that enclose a root
        (Newton converges quadratically to the root the box contains); for an underdetermined
        one it says that the box meets the solution set near its centre. Used to mark the
        solution boxes of Algorithm 3.1 as certified. \e box is over the system's variables. */
    bool certifyByNewton(const System &system, const Box &box, const NewtonOptions &options = {});
}
