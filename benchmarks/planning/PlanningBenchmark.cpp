// Singularity-free planning benchmark (book ch. 5): the bundled problems and the CuikSuite's 3-RPR,
// our atlas planners beside OMPL's planners on its constrained spaces, through ompl::tools::Benchmark
// (one .log per problem and space, for ompl_benchmark_statistics / Planner Arena) with a summary
// table on stdout. Also times a full atlas and re-queries inside it.
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include <boost/program_options.hpp>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include "singularis/benchmarking/Experiment.h"
#include "singularis/benchmarking/Summary.h"
#include "singularis/mechanisms/InputError.h"
#include "singularis/planners/AtlasAStar.h"
#include "singularis/planners/PlanningContext.h"
#include "singularis/planners/PlanningProblem.h"
#include "singularis/plugins/PluginRegistry.h"

namespace po = boost::program_options;
using namespace singularis;

namespace
{
    std::vector<std::string> split(const std::string &text)
    {
        std::vector<std::string> items;
        std::stringstream in(text);
        for (std::string item; std::getline(in, item, ',');)
            if (!item.empty())
                items.push_back(item);
        return items;
    }

    std::string problemPath(const std::string &name)
    {
        for (const char *dir : {SINGULARIS_MODELS_DIR, SINGULARIS_PLANNING_BENCHMARKS_DIR})
        {
            const std::string path = std::string(dir) + "/" + name + ".yaml";
            if (std::filesystem::exists(path))
                return path;
        }
        return name;  // a path given on the command line
    }

    /** `atlas_astar` or `NAME@space` (an OMPL planner on atlas, projected or tangent_bundle). */
    struct PlannerChoice
    {
        std::string name;
        std::string space;
    };

    PlannerChoice parseChoice(const std::string &text)
    {
        const auto at = text.find('@');
        if (text.rfind("atlas_", 0) == 0)
            return {text, "projected"};
        if (at == std::string::npos)
            return {text, "atlas"};
        return {text.substr(0, at), text.substr(at + 1)};
    }

    void runProblem(const std::string &name, const std::vector<PlannerChoice> &choices,
                    const plugins::PluginRegistry &registry, const ompl::tools::Benchmark::Request &request,
                    const std::string &logDir)
    {
        const auto problem = std::make_shared<const planners::PlanningProblem>(planners::loadPlanningProblem(problemPath(name)));
        std::map<std::string, std::vector<std::string>> bySpace;
        for (const auto &c : choices)
            bySpace[c.space].push_back(c.name);
        for (const auto &[space, names] : bySpace)
        {
            benchmarking::Experiment experiment = benchmarking::makeExperiment(name + "@" + space, problem, space, registry);
            for (const auto &plannerName : names)
                benchmarking::addPlanner(experiment, registry, plannerName);
            const benchmarking::ExperimentResult result = benchmarking::runExperiment(
                experiment, request, logDir.empty() ? "" : logDir + "/" + experiment.name + ".log");
            for (const auto &s : benchmarking::summarize(result.data))
                std::cout << std::left << std::setw(24) << name << std::setw(34) << (s.planner + "@" + space) << std::right
                          << std::setw(5) << s.solved << "/" << std::setw(3) << s.runs << std::setw(6) << s.noPathProved
                          << std::setw(6) << s.verified << std::fixed << std::setprecision(4) << std::setw(11)
                          << s.medianTime << std::setw(10) << s.medianCpu << std::setw(10) << s.medianSolve
                          << std::setw(10) << s.medianSearch
                          << std::setw(9) << std::setprecision(0)
                          << s.medianCharts << std::setprecision(3) << std::setw(10) << s.medianLength << "\n"
                          << std::flush;
        }
    }

    /** The full atlas of the start's component, then re-queries inside it (Sect. 5.3.3). */
    void fullAtlas(const std::string &name, double timeLimit)
    {
        const planners::PlanningProblem problem = planners::loadPlanningProblem(problemPath(name));
        planners::PlanningContext context = planners::makePlanningContext(problem, planners::ConstrainedSpaceType::Projected);
        auto planner = std::make_shared<planners::AtlasAStar>(context.setup->getSpaceInformation());
        planners::configurePlanner(*planner, problem, context);
        planner->setFullAtlas(true);
        context.setup->setPlanner(planner);
        const double cpu = benchmarking::processSeconds();
        const auto status = context.setup->solve(planners::timeLimitCondition(timeLimit));
        std::cout << std::left << std::setw(24) << name << "full atlas: " << ompl::base::PlannerStatus(status).asString()
                  << ", " << planner->atlas()->chartCount() << " charts in " << std::setprecision(3)
                  << context.setup->getLastPlanComputationTime() << " s (cpu " << benchmarking::processSeconds() - cpu << " s)";
        if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
        {
            // Re-query: the same start and goal, answered by a graph search on the chart graph.
            context.setup->getProblemDefinition()->clearSolutionPaths();
            const ompl::time::point begin = ompl::time::now();
            const auto again = context.setup->solve(planners::timeLimitCondition(timeLimit));
            std::cout << "; re-query " << ompl::base::PlannerStatus(again).asString() << " in "
                      << ompl::time::seconds(ompl::time::now() - begin) << " s";
        }
        std::cout << "\n";
    }
}

int main(int argc, char **argv)
{
    po::options_description options("bench_planning");
    options.add_options()("help,h", "this help")("runs", po::value<unsigned>()->default_value(10), "runs per planner")(
        "time-limit", po::value<double>()->default_value(30.0), "seconds per run")(
        "problems", po::value<std::string>()->default_value(
                        "sinusoid-plan,sinusoid-cuik,three-rrr-plan,three-rrr-disconnected,three-rrr-mode-change,three-rpr-cuik"),
        "problem files (bundled names, benchmarks/planning names, or paths)")(
        "planners",
        po::value<std::string>()->default_value(
            "atlas_astar,atlas_gbf,RRTConnect@atlas,RRTConnect@projected,RRT@atlas,KPIECE1@projected,PRM@atlas"),
        "atlas planners, and OMPL planners as NAME@atlas|projected|tangent_bundle")(
        "full-atlas", po::value<std::string>()->default_value("sinusoid-plan,three-rpr-cuik"),
        "problems whose full atlas is timed")("seed", po::value<unsigned>()->default_value(1), "OMPL random seed")(
        "log-dir", po::value<std::string>()->default_value(""), "where to write the OMPL .log files");
    po::variables_map vm;
    try
    {
        po::store(po::parse_command_line(argc, argv, options), vm);
        po::notify(vm);
    }
    catch (const po::error &e)
    {
        std::cerr << e.what() << "\n" << options;
        return 2;
    }
    if (vm.count("help"))
    {
        std::cout << options;
        return 0;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(vm["seed"].as<unsigned>());
    const plugins::PluginRegistry registry = plugins::builtinPlugins();
    std::vector<PlannerChoice> choices;
    for (const auto &text : split(vm["planners"].as<std::string>()))
        choices.push_back(parseChoice(text));

    ompl::tools::Benchmark::Request request(vm["time-limit"].as<double>(), 4096.0, vm["runs"].as<unsigned>(), 0.05,
                                            false, false, false);
    std::cout << std::left << std::setw(24) << "problem" << std::setw(34) << "planner@space" << std::right << std::setw(9)
              << "solved" << std::setw(6) << "none" << std::setw(6) << "ok" << std::setw(11) << "median s" << std::setw(10) << "cpu s" << std::setw(10) << "solve s" << std::setw(10) << "search s" << std::setw(9) << "charts"
              << std::setw(10) << "length" << "\n";
    try
    {
        for (const auto &name : split(vm["problems"].as<std::string>()))
            runProblem(name, choices, registry, request, vm["log-dir"].as<std::string>());
        for (const auto &name : split(vm["full-atlas"].as<std::string>()))
            fullAtlas(name, 10.0 * vm["time-limit"].as<double>());
    }
    catch (const mechanisms::InputError &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
    catch (const std::exception &e)  // e.g. a log that cannot be written
    {
        std::cerr << "bench_planning: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
