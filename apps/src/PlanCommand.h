#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <ompl/base/Planner.h>

#include "Portrait.h"
#include "singularis/planners/Atlas.h"
#include "singularis/planners/PlanningContext.h"
#include "singularis/planners/PlanningProblem.h"

namespace singularis::apps
{
    /** What `singularis plan` found. */
    struct PlanReport
    {
        std::string status;                  ///< planStatus(): solved, no_path, timeout or failed
        std::string planner;
        std::vector<Eigen::VectorXd> states; ///< dense path in the ambient space (empty unless solved)
        std::size_t charts = 0;
        double seconds = 0.0;                ///< OMPL's plan computation time
        std::optional<double> searchSeconds; ///< atlas planners: AtlasPlanner::searchSeconds()
        std::optional<double> solveSeconds;  ///< atlas planners: AtlasPlanner::solveSeconds()
        bool interrupted = false;            ///< stopped by Ctrl-C (a timeout, or an optimising planner's path)
        std::string stoppedBy;               ///< stopCause(): of a timeout or an interrupted run; empty otherwise
        std::string failure;                 ///< of a failed run: planFailure(); empty otherwise
    };

    /** A finished planner run: its OMPL objects (the atlas planners keep their atlas) and report. */
    struct PlanRun
    {
        planners::PlanningContext context;
        ompl::base::PlannerPtr planner;
        PlanReport report;

        /** The atlas of an atlas planner, else nullptr. */
        const planners::Atlas *atlas() const;
    };

    /** path.json's status of a planner's outcome: "solved"; "no_path" (an atlas planner's atlas
        closed); "timeout" (a limit or Ctrl-C stopped it, also with an OMPL planner's approximate
        solution); or "failed", the planner having given up for another reason (planFailure()). */
    std::string planStatus(ompl::base::PlannerStatus status, const ompl::base::Planner &planner);
    /** Why a run failed: "invalid_start", "invalid_goal", "aborted", "unrecognized_goal_type",
        "crash" or "unknown"; empty when its status is not "failed". */
    std::string planFailure(ompl::base::PlannerStatus status, const ompl::base::Planner &planner);
    /** The JSON of an atlas's failed expansions (null without an atlas), and, for a no_path
        whose atlas has some, a note on stderr that the closure holds at this resolution only. */
    nlohmann::json failedExpansionsJson(const planners::Atlas *atlas, const std::string &status);
    /** The head of `plan`'s last stderr line, for both problem kinds: "plan: STATUS [(failure)] in
        T s, N charts [(stopped by X)]". */
    std::string planSummary(const std::string &status, const std::string &failure, double seconds,
                            std::size_t charts, const std::string &stoppedBy);
    /** `plan`'s exit code: 130 after Ctrl-C, 1 for timeout and failed, 0 for solved and no_path. */
    int planExitCode(const std::string &status, bool interrupted);
    /** What stopped a run: "interrupt" after Ctrl-C (whatever its status); for a timeout, an atlas
        planner's limit ("max_charts", "max_memory"), else "time_limit"; empty otherwise. */
    std::string stopCause(const ompl::base::Planner &planner, const std::string &status, bool interrupted);
    /** An atlas planner reports its progress on stderr ("plan: N charts, T s, M MB", the atlas's
        memory last, as AtlasPlanner::setProgressCallback calls it); other planners are left as
        they are. */
    void showProgress(ompl::base::Planner &planner);
    /** The charts of the solve: an atlas planner's own, or those of OMPL's AtlasStateSpace
        (`space: atlas`); 0 for other spaces. */
    std::size_t chartCount(const ompl::base::Planner &planner, const ompl::geometric::SimpleSetup &setup);
    /** The plugin name of a planner given as a plugin name or as ompl:NAME, in any letter case. */
    std::string registeredPlannerName(const std::string &name);

    /** "unknown planner 'P' (known: ...)" when `name` (a plugin name, or ompl:NAME) is not
        registered; empty otherwise. */
    std::string unknownPlannerMessage(const std::string &name);

    /** The planner a problem file names, checked: an unknown one is an InputError at its
        `planner` key. */
    void checkFilePlanner(const std::string &file, const planners::PlannerSettings &settings);

    /** Runs `plannerName` (`atlas_astar`, `atlas_gbf` or `ompl:NAME`, from the plugin registry) on
        the problem for at most `timeLimit` seconds, or until `*interrupt` is raised, with progress
        on stderr. Throws UsageError for an unknown planner. */
    PlanRun runPlanner(const planners::PlanningProblem &problem, const std::string &plannerName, double timeLimit,
                       const std::atomic<bool> *interrupt = nullptr);
    /** The context and planner of runPlanner, configured as for a run (the file's `parameters:`
        set, an InputError at a bad one) but not solved. */
    PlanRun preparePlanner(const planners::PlanningProblem &problem, const std::string &plannerName);

    /** path.json: status, states as named coordinates (and b), det_Ly (det_Lz), residual_max,
        length, charts, time_s, interrupted. */
    nlohmann::json planJson(const planners::PlanningProblem &problem, const planners::PlanningContext &context,
                            const PlanReport &report);

    /** The explored charts (centres; their polygons when the manifold is 2-D), the path, start and
        goal and, when two plotted coordinates and `fixed` determine the configuration, the watched
        singularity locus, all on the two plotted coordinates. The locus is drawn from
        `singularityBoxes` (boxes of a computed singularity set projected on the plotted
        coordinates) when given, else sampled on a grid. */
    std::string planSvg(const planners::PlanningProblem &problem, const planners::PlanningContext &context,
                        const PlanReport &report, const planners::Atlas *atlas,
                        const std::vector<ProjectedBox> &singularityBoxes = {});
}
