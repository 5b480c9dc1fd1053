#include "singularis/benchmarking/Summary.h"

#include <algorithm>
#include <cmath>

namespace singularis::benchmarking
{
    namespace
    {
        bool flag(const ompl::tools::Benchmark::RunProperties &run, const std::string &key)
        {
            const auto it = run.find(key);
            return it != run.end() && it->second == "1";
        }

        double value(const ompl::tools::Benchmark::RunProperties &run, const std::string &key)
        {
            const auto it = run.find(key);
            return it == run.end() ? std::nan("") : std::stod(it->second);
        }
    }

    double median(std::vector<double> v)
    {
        v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
        if (v.empty())
            return std::nan("");
        std::sort(v.begin(), v.end());
        return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    }

    std::vector<PlannerSummary> summarize(const ompl::tools::Benchmark::CompleteExperiment &experiment)
    {
        std::vector<PlannerSummary> summaries;
        for (const auto &p : experiment.planners)
        {
            PlannerSummary s;
            s.planner = p.name;
            s.runs = static_cast<unsigned>(p.runs.size());
            std::vector<double> time, cpu, search, solve, charts, length;
            s.minClearance = INFINITY;
            for (const auto &run : p.runs)
            {
                const bool solved = flag(run, "solved BOOLEAN") &&
                                    value(run, "status ENUM") == ompl::base::PlannerStatus::EXACT_SOLUTION;
                s.solved += solved;
                s.verified += solved && flag(run, "path_verified BOOLEAN");
                s.noPathProved += flag(run, "no_path_proved BOOLEAN");
                time.push_back(value(run, "time REAL"));
                cpu.push_back(value(run, "cpu time REAL"));
                charts.push_back(value(run, "charts INTEGER"));
                if (run.count("search time REAL"))
                    search.push_back(value(run, "search time REAL"));
                if (run.count("solve time REAL"))
                    solve.push_back(value(run, "solve time REAL"));
                if (solved)
                {
                    length.push_back(value(run, "dense length REAL"));
                    s.minClearance = std::min(s.minClearance, value(run, "min_abs_det_Ly REAL"));
                }
            }
            s.medianTime = median(time);
            s.medianCpu = median(cpu);
            s.medianCharts = median(charts);
            s.medianSearch = search.empty() ? std::nan("") : median(search);
            s.medianSolve = solve.empty() ? std::nan("") : median(solve);
            s.medianLength = median(length);
            if (!std::isfinite(s.minClearance))
                s.minClearance = std::nan("");
            summaries.push_back(s);
        }
        return summaries;
    }
}
