#pragma once

#include <string>
#include <vector>

#include "singularis/solver/Interval.h"

namespace singularis::solver
{
    /** An axis-aligned box: one interval per variable of a System. */
    using Box = std::vector<Interval>;

    /** A solution box of Algorithm 3.1 (size ≤ σ, not discarded). `certified` is true when Newton
        from its centre converged to a point inside it. */
    struct SolutionBox
    {
        Box box;
        bool certified = false;
    };

    /** Counters of a branch-and-prune run. `complete` is false when a limit (time, boxes) or an
        interruption stopped it before every box was processed. */
    struct SolverStats
    {
        double timeSeconds = 0.0;
        long boxesProcessed = 0;
        long lpsSolved = 0;
        long solutionBoxes = 0;
        long emptyBoxes = 0;
        bool complete = true;
        long pendingBoxes = 0;   ///< boxes left unprocessed when a limit stopped the run
        long lpsFailed = 0;      ///< LPs not proven optimal (their bounds were left unchanged)
        long lpIterations = 0;   ///< simplex iterations of all LPs
        long certifiedBoxes = 0; ///< solution boxes certified by Newton
        long eliminatedVariables = 0;  ///< variables eliminated by affine equations before the search
    };

    /** A box approximation of a solution set (Sect. 3.3): the solution boxes over the variables of
        the system that was solved (auxiliaries of the quadratic form dropped). */
    struct BoxSet
    {
        std::vector<std::string> variables;
        std::vector<SolutionBox> boxes;
        /** The boxes a limit or an interruption left unprocessed (stats.pendingBoxes of them), over
            the same variables: every solution lies in `boxes` or here. Empty when stats.complete. */
        std::vector<Box> pending;
        SolverStats stats;
    };
}
