// Wrench-feasible planning benchmark (book ch. 6): the rows of Table 6.1 that the bundled hexapod
// files reproduce, each solved by AtlasGBF and AtlasAStar (one thread), timed in CPU seconds beside
// the book's times.
#include <algorithm>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <ompl/util/Console.h>

#include "singularis/mechanisms/InputError.h"
#include "singularis/planners/AtlasPlanner.h"
#include "singularis/planners/HexapodPlanning.h"
#include "singularis/plugins/PluginRegistry.h"

namespace po = boost::program_options;
using namespace singularis;

namespace
{
    /** A row of Table 6.1: the bundled file that poses it, the book's times as printed (">6000", "<50")
        and their numbers for the speed-up. */
    struct Row
    {
        std::string robot, path, constraints, file;
        std::string bookGbf, bookAStar;
        double bookGbfSeconds, bookAStarSeconds;
    };

    const std::vector<Row> kRows = {
        {"1", "q_s -> q_g", "x, y, z, sigma fixed", "robocrane-rotation", "29", "62", 29, 62},
        {"1", "q_s' -> q_g", "x, y, z, sigma fixed", "robocrane-rotation-theta0", "6", "12", 6, 12},
        {"1", "q_s'' -> q_g", "x, y, z, sigma fixed", "robocrane-rotation-theta0b", "5", "9", 5, 9},
        {"2", "q1 -> q2", "Eq. (6.19)", "hexacrane-sphere-q1q2", "12", "2", 12, 2},
        {"2", "q2 -> q3", "Eq. (6.19)", "hexacrane-sphere", "30", "14", 30, 14},
        {"2", "q2 -> q3", "Eq. (6.19), sigma free", "hexacrane-sphere-torsion", "56", "166", 56, 166},
        {"2", "q2 -> q3", "unconstrained", "hexacrane-unconstrained", "40", ">6000", 40, 6000},
        {"Li et al.", "p_s -> p_g", "phi, theta, sigma, z fixed", "li-gough-stewart-plane", "70", "578", 70, 578},
        {"Li et al.", "p_s -> p_g", "phi, theta, sigma fixed", "li-gough-stewart-space", "90", "5400", 90, 5400},
        {"INRIA Hand", "q_s -> q_g", "unconstrained", "inria-left-hand", "<50", "<100", 50, 100},
    };

    struct Run
    {
        bool solved = false;
        bool noPath = false;  ///< the atlas closed without reaching the goal
        double cpuSeconds = 0.0;
        std::size_t charts = 0;
    };

    double cpuSeconds()
    {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }

    Run run(const planners::HexapodPlanningProblem &problem, const std::string &plannerName, double timeLimit)
    {
        planners::HexapodPlanningContext c =
            planners::makeHexapodPlanningContext(problem, planners::ConstrainedSpaceType::Projected);
        static const plugins::PluginRegistry registry = plugins::builtinPlugins();
        const ompl::base::PlannerPtr planner = registry.planners().get(plannerName)(c.setup->getSpaceInformation());
        planners::configureHexapodPlanner(*planner, problem);
        c.setup->setPlanner(planner);
        c.setup->setup();
        Run r;
        const double begin = cpuSeconds();
        r.solved = c.setup->solve(planners::timeLimitCondition(timeLimit)) == ompl::base::PlannerStatus::EXACT_SOLUTION;
        r.cpuSeconds = cpuSeconds() - begin;
        const auto &atlasPlanner = static_cast<const planners::AtlasPlanner &>(*planner);
        r.noPath = atlasPlanner.noPathProved();
        r.charts = atlasPlanner.atlas() ? atlasPlanner.atlas()->chartCount() : 0;
        return r;
    }

    /** "s (charts)" of the median run by time, or "timeout" ("no_path") when a run did not solve. */
    std::string measure(const planners::HexapodPlanningProblem &problem, const std::string &plannerName, int runs,
                        double timeLimit, double &seconds)
    {
        std::vector<Run> results;
        for (int k = 0; k < runs; ++k)
        {
            results.push_back(run(problem, plannerName, timeLimit));
            if (!results.back().solved)
            {
                seconds = -1.0;
                return results.back().noPath ? "no_path" : "timeout";
            }
        }
        std::sort(results.begin(), results.end(), [](const Run &a, const Run &b) { return a.cpuSeconds < b.cpuSeconds; });
        const Run &median = results[results.size() / 2];
        seconds = median.cpuSeconds;
        std::ostringstream out;
        out << std::fixed << std::setprecision(2) << median.cpuSeconds << " (" << median.charts << ")";
        return out.str();
    }

    std::string ratio(double book, double ours)
    {
        if (ours <= 0.0)
            return "-";
        std::ostringstream out;
        out << std::fixed << std::setprecision(0) << book / ours << "x";
        return out.str();
    }
}

int main(int argc, char **argv)
{
    po::options_description options("bench_hexapod: the rows of book Table 6.1");
    options.add_options()("help", "this message")(
        "runs", po::value<int>()->default_value(1), "runs per row and planner (the median is printed)")(
        "time-limit", po::value<double>()->default_value(120.0), "seconds per run; a row that exceeds it prints timeout")(
        "rows", po::value<std::string>()->default_value(""), "only the rows whose file name contains this text");
    try
    {
        po::variables_map vm;
        po::store(po::parse_command_line(argc, argv, options), vm);
        po::notify(vm);
        const int runs = vm["runs"].as<int>();
        const double timeLimit = vm["time-limit"].as<double>();
        if (vm.count("help") || runs < 1 || !(timeLimit > 0.0))
        {
            std::cout << options;
            return vm.count("help") ? 0 : 2;
        }
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        std::cout << "| Robot | Path | Pose constraints | n/m (ours) | GBF s (charts) | A* s (charts) | book GBF | book A* | "
                     "speed-up GBF | speed-up A* |\n|---|---|---|---|---|---|---|---|---|---|\n";
        for (const Row &row : kRows)
        {
            if (row.file.find(vm["rows"].as<std::string>()) == std::string::npos)
                continue;
            const planners::HexapodPlanningProblem problem =
                planners::loadHexapodPlanningProblem(std::string(SINGULARIS_MODELS_DIR) + "/" + row.file + ".yaml");
            const state_spaces::WrenchFeasibleConstraint constraint(problem.file.hexapod, problem.pose, problem.domain);
            double gbf = 0.0, astar = 0.0;
            const std::string gbfText = measure(problem, "atlas_gbf", runs, timeLimit, gbf);
            const std::string astarText = measure(problem, "atlas_astar", runs, timeLimit, astar);
            std::cout << "| " << row.robot << " | " << row.path << " | " << row.constraints << " | "
                      << constraint.getManifoldDimension() << "/" << constraint.getAmbientDimension() << " | " << gbfText
                      << " | " << astarText << " | " << row.bookGbf << " | " << row.bookAStar << " | "
                      << ratio(row.bookGbfSeconds, gbf) << " | " << ratio(row.bookAStarSeconds, astar) << " |"
                      << std::endl;
        }
    }
    catch (const po::error &e)
    {
        std::cerr << e.what() << "\n" << options;
        return 2;
    }
    catch (const mechanisms::InputError &e)
    {
        std::cerr << e.what() << "\n";
        return 1;
    }
    return 0;
}
