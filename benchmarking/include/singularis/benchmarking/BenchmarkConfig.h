#pragma once

#include <string>
#include <vector>

#include "singularis/planners/PlanningProblem.h"
#include "singularis/plugins/PluginRegistry.h"

namespace singularis::benchmarking
{
    /** Which solution paths a benchmark writes next to its log. */
    enum class SavePaths
    {
        None,
        All,      ///< every solved run
        Shortest  ///< the shortest solved run of each planner
    };

    /** One planner instance of a benchmark: a registry name, its label and its parameters. */
    struct PlannerInstance
    {
        std::string planner;                             ///< name in the planner registry
        std::string label;                               ///< the planner's name in the log ("" keeps OMPL's)
        std::vector<planners::PlannerParameter> parameters;
        int line = 0;                                    ///< where it was declared
    };

    /** A benchmark: one planning problem on one or more state spaces, planner instances, and
        the limits of ompl::tools::Benchmark (docs/benchmarks.md). */
    struct BenchmarkConfig
    {
        std::string file;                        ///< the config file
        std::string name;                        ///< experiment name (default: the world's stem)
        std::string world;                       ///< the YAML problem file, resolved against the config's folder
        planners::QueryOverrides overrides;      ///< start.NAME / goal.NAME
        std::vector<std::string> spaces;         ///< state-space kinds (default: the world's `space`)
        double timeLimit = 5.0;                  ///< seconds per run
        double memLimit = 4096.0;                ///< MB per run
        unsigned runCount = 10;
        std::string output;                      ///< log file (default NAME.log, relative to the working folder)
        SavePaths savePaths = SavePaths::None;
        bool simplify = true;
        unsigned seed = 1;                       ///< OMPL's random seed
        std::vector<PlannerInstance> planners;
    };

    /** Reads a benchmark config: an OMPL.app-style INI file (`.cfg`) with sections [problem]
        (name, world, start.NAME, goal.NAME, statespace), [benchmark] (time_limit, mem_limit,
        run_count, output, save_paths, simplify, seed) and [planner] (a bare `rrtconnect=` line
        adds an instance, `rrtconnect.range=0.5` sets a parameter of the last one, `rrtconnect.name=`
        relabels it), or the same content as YAML (`.yaml`, `.yml`). Planner names match the
        registry's case-insensitively; state spaces must be registered. Throws
        mechanisms::InputError (file:line) naming what was expected, before anything runs. */
    BenchmarkConfig loadBenchmarkConfig(const std::string &path, const plugins::PluginRegistry &registry);
}
