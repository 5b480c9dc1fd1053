#pragma once

#include <optional>
#include <string>

#include <ompl/base/Planner.h>

#include "singularis/planners/HexapodPlanning.h"

namespace singularis::apps
{
    /** A hexapod problem's context and planner, configured as `plan` runs them. */
    struct HexapodPlanRun
    {
        planners::HexapodPlanningContext context;
        ompl::base::PlannerPtr planner;
    };

    /** The planner `plannerName` (from the plugin registry) on the problem's context, its file's
        `parameters:` set (an InputError at a bad one), not solved. Throws UsageError for an
        unknown planner. */
    HexapodPlanRun prepareHexapodPlanner(const planners::HexapodPlanningProblem &problem, const std::string &plannerName);

    /** `singularis plan` on a hexapod file (docs/planning.md §6): the wrench-feasible navigation
        manifold (6.13) with the file's pose constraints, the planner of the file or `planner`, and
        path.json with every state re-checked by mechanisms::checkWrenchFeasibility; with `svg`, the
        explored charts and the path on the problem's two `plot` coordinates. Returns the exit code
        (0 solved or no_path, 1 timeout, 130 after Ctrl-C). */
    int planHexapod(const std::string &file, const std::optional<std::string> &planner,
                    const std::optional<double> &timeLimit, const std::string &out,
                    const std::optional<std::string> &svg);
}
