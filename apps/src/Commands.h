#pragma once

#include <string>
#include <vector>

namespace singularis::apps
{
    /** Thrown for a bad command line: printed with the usage, exit code 2. */
    struct UsageError
    {
        std::string message;
    };

    /** `singularis check FILE.yaml`: validates and prints the summary of a mechanism. */
    int checkCommand(const std::vector<std::string> &args);

    /** `singularis solve-config FILE.yaml --inputs name=value,... [--seed name=value,...]`. */
    int solveConfigCommand(const std::vector<std::string> &args);

    /** `singularis plan PROBLEM.yaml --out path.json [--planner P] [--time-limit T] [--seed S] [--svg F]` (PlanCommand.cpp). */
    int planCommand(const std::vector<std::string> &args);

    /** `singularis singularities FILE.yaml --set SET --sigma S --out boxes.json [...]` (SingularitiesCommand.cpp). */
    int singularitiesCommand(const std::vector<std::string> &args);

    /** `singularis benchmark CONFIG [...]`: an OMPL.app-style (.cfg) or YAML benchmark config through
        ompl::tools::Benchmark, one .log per state space (BenchmarkCommand.cpp). */
    int benchmarkCommand(const std::vector<std::string> &args);

    /** `singularis competition DIR --planners P,... --out DIR [...]`: every problem file of a folder ×
        planners, one .log per (problem, planner), skipped when it exists (BenchmarkCommand.cpp). */
    int competitionCommand(const std::vector<std::string> &args);
    /** `singularis validity FILE.yaml [--coords name=value,...]`: the file's `validity:` checkers at
        one configuration, as JSON (ValidityCommand.cpp). */
    int validityCommand(const std::vector<std::string> &args);

    /** `singularis wrench-slice HEXAPOD.yaml --axes A,B --range lo:hi,lo:hi --fix n=v,... --svg F`: a 2-D
        slice of the wrench-feasible C-space as in Fig. 6.7 (WrenchSliceCommand.cpp). */
    int wrenchSliceCommand(const std::vector<std::string> &args);

    /** `singularis demo [--problem PROBLEM.yaml] [...]`: the watched singularity set of a planning
        problem (bundled: the sinusoid of Sect. 5.4), a path around it, and an SVG of both (DemoCommand.cpp). */
    int demoCommand(const std::vector<std::string> &args);
}
