#pragma once

#include <vector>

#include <Eigen/Core>

#include "singularis/planners/PlanningContext.h"
#include "singularis/planners/PlanningProblem.h"

namespace singularis::benchmarking
{
    /** What a re-check of a solution path found, state by state. */
    struct PathCheck
    {
        bool verified = false;   ///< every check below passed
        double residualMax = 0;  ///< max |F(x)| (Φ, `fixed` and, avoiding, det·b − 1)
        double minAbsDetLy = 0;  ///< min |det L_y| (NaN when L_y is not square)
        double maxStep = 0;      ///< largest distance between consecutive states
    };

    /** Re-checks a dense path after a run, independently of the planner that found it: it starts
        at the start and ends within `goalTolerance` of the goal, consecutive states are at most
        2δ apart, and at every state |F(x)| ≤ 1e-6, q lies in the variable ranges and, avoiding
        singularities, |det| ≥ 1/b_max with the start's sign (det L_y by its own LU, Sect. 5.2). */
    PathCheck verifyPath(const planners::PlanningProblem &problem, const planners::PlanningContext &context,
                         const std::vector<Eigen::VectorXd> &states, double goalTolerance);
}
