#pragma once

#include <functional>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <yaml-cpp/yaml.h>

#include "singularis/mechanisms/YamlReader.h"

namespace singularis::planners
{
    /** A planner parameter given by name in `planning: parameters:`, with where its value and its
        name were written. */
    struct PlannerParameter
    {
        std::string name;
        std::string value;
        int line = 0;
        int column = 0;
        int nameLine = 0;
        int nameColumn = 0;
    };

    /** The planner keys of a `planning:` section shared by mechanism and hexapod problems
        (docs/planning.md §2); the defaults are the mechanisms' (a hexapod problem sets its own). */
    struct PlannerSettings
    {
        std::string planner = "atlas_astar";
        int plannerLine = 0;    ///< where `planner` is written (1-based; 0: not in the file)
        int plannerColumn = 0;
        double timeLimit = 10.0;                  ///< seconds
        double radius = 0.25;                     ///< r
        double epsilon = 0.25;                    ///< ε (5.10)
        double alpha = 0.39269908169872414;       ///< π/8, tangent angle threshold (5.11)
        double delta = 0.05;                      ///< path resolution
        unsigned maxCharts = 1000000;
        bool fullAtlas = false;
        std::string space = "projected";          ///< OMPL planners: atlas | projected | tangent_bundle
        std::vector<PlannerParameter> parameters; ///< further planner parameters, by name
    };

    /** Stops after `seconds`; never, for +∞ (OMPL's timed condition overflows its clock on an
        infinite duration and stops at once). */
    ompl::base::PlannerTerminationCondition timeLimitCondition(double seconds);

    /** A positive number at `node`; InputError "expected WHAT as a positive number" otherwise. */
    double readPositive(const mechanisms::YamlReader &in, const YAML::Node &node, const std::string &what);

    /** Reads `planner`, `time_limit`, `r`, `epsilon`, `alpha` (< π/2), `delta`, `max_charts`
        (2 … 10⁸), `full_atlas`, `space` and `parameters` from `planning` into `settings`; absent
        keys keep their values. Every bad value is an InputError at its node. */
    void readPlannerSettings(const mechanisms::YamlReader &in, const YAML::Node &planning, PlannerSettings &settings);

    /** `plot`: a list of two `noun`s (e.g. "named coordinate"), each accepted by `known`; an
        InputError "'plot' names 'N', which is not WHICH" at a name it rejects. */
    std::vector<std::string> readPlot(const mechanisms::YamlReader &in, const YAML::Node &node, const std::string &noun,
                                      const std::function<bool(const std::string &)> &known, const std::string &which);
}
