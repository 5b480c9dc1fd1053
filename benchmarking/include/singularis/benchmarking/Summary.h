#pragma once

#include <string>
#include <vector>

#include <ompl/tools/benchmark/Benchmark.h>

namespace singularis::benchmarking
{
    /** One planner's runs of an experiment, summarised. Medians are NaN without data. */
    struct PlannerSummary
    {
        std::string planner;
        unsigned runs = 0;
        unsigned solved = 0;       ///< exact solutions
        unsigned verified = 0;     ///< solved runs whose path passed verifyPath
        unsigned noPathProved = 0;
        double medianTime = 0;     ///< wall seconds, all runs
        double medianCpu = 0;      ///< CPU seconds, all runs
        double medianSearch = 0;   ///< AtlasPlanner::searchSeconds(), all runs (NaN: not an atlas planner)
        double medianSolve = 0;    ///< AtlasPlanner::solveSeconds(), all runs (NaN: not an atlas planner)
        double medianCharts = 0;
        double medianLength = 0;   ///< dense path length, solved runs
        double minClearance = 0;   ///< least min |det L_y| over the solved runs
    };

    std::vector<PlannerSummary> summarize(const ompl::tools::Benchmark::CompleteExperiment &experiment);

    double median(std::vector<double> values);
}
