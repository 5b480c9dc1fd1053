#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ompl/tools/benchmark/Benchmark.h>

#include "singularis/benchmarking/BenchmarkConfig.h"
#include "singularis/planners/PlanningContext.h"
#include "singularis/planners/PlanningProblem.h"
#include "singularis/plugins/PluginRegistry.h"

namespace singularis::benchmarking
{
    /** One planning problem on one state space with its planners, all built (and every input
        checked) before anything runs: one OMPL experiment, one .log. */
    struct Experiment
    {
        std::string name;   ///< PROBLEM@SPACE
        std::string space;  ///< the state-space kind
        std::shared_ptr<const planners::PlanningProblem> problem;
        planners::PlanningContext context;
        std::vector<ompl::base::PlannerPtr> planners;
    };

    /** The dense path of a solved run. */
    struct RunPath
    {
        std::string planner;  ///< as in the log
        unsigned run = 0;     ///< 0-based
        double length = 0.0;
        std::vector<Eigen::VectorXd> states;  ///< (q, b): MechanismConstraint::expandedState
    };

    /** What ompl::tools::Benchmark recorded, and the solution paths. */
    struct ExperimentResult
    {
        ompl::tools::Benchmark::CompleteExperiment data;
        std::vector<RunPath> paths;
    };

    /** Called after every run: experiment, planner (as in the log), 0-based run, its properties. */
    using RunObserver = std::function<void(const std::string &, const std::string &, unsigned,
                                           const ompl::tools::Benchmark::RunProperties &)>;

    /** CPU seconds of this process (the `cpu time` of a run): the machine may be shared, wall
        time alone misleads. */
    double processSeconds();

    /** True for the planners that build their own atlas (atlas_astar, atlas_gbf): they run on
        the `projected` space whatever the config asks for. */
    bool ownsItsAtlas(const std::string &planner);

    /** An experiment without planners: the problem's OMPL objects on the registered `space`. */
    Experiment makeExperiment(const std::string &name, std::shared_ptr<const planners::PlanningProblem> problem,
                              const std::string &space, const plugins::PluginRegistry &registry);

    /** Adds a registered planner, configured by the problem (planners::configurePlanner), then by
        `parameters` (errors name `file`), and relabelled when `label` is not empty. */
    void addPlanner(Experiment &experiment, const plugins::PluginRegistry &registry, const std::string &planner,
                    const std::string &label = {}, const std::vector<planners::PlannerParameter> &parameters = {},
                    const std::string &file = {});

    /** The experiments of a config: its world loaded with the start/goal overrides, one experiment
        per state space (the config's `statespace`, else the world's `space`; `projected` for the
        planners that own their atlas), named NAME@SPACE. */
    std::vector<Experiment> makeExperiments(const BenchmarkConfig &config, const plugins::PluginRegistry &registry);

    /** Runs an experiment through ompl::tools::Benchmark and, when `logPath` is not empty, writes
        its .log atomically (a temporary file renamed over it). Each run gets, besides OMPL's
        properties: `cpu time REAL`, `dense length REAL`, `min_abs_det_Ly REAL`, `residual_max REAL`,
        `charts INTEGER`, `path_verified BOOLEAN` (verifyPath on the dense path) and
        `no_path_proved BOOLEAN`. Throws std::runtime_error when the log cannot be written. */
    ExperimentResult runExperiment(Experiment &experiment, const ompl::tools::Benchmark::Request &request,
                                   const std::string &logPath, const RunObserver &observer = {});
}
