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

#include <ctime>

#include <boost/program_options.hpp>
#include <ompl/base/spaces/constraint/AtlasStateSpace.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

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

    /** CPU seconds of this process: the machine may be shared, wall time alone misleads. */
    double processSeconds()
    {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }

    double median(std::vector<double> v)
    {
        if (v.empty())
            return std::nan("");
        std::sort(v.begin(), v.end());
        return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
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
        const planners::PlanningProblem problem = planners::loadPlanningProblem(problemPath(name));
        std::map<std::string, std::vector<std::string>> bySpace;
        for (const auto &c : choices)
            bySpace[c.space].push_back(c.name);
        for (const auto &[space, names] : bySpace)
        {
            planners::PlanningContext context = planners::makePlanningContext(problem, planners::parseSpaceType(space));
            ompl::tools::Benchmark benchmark(*context.setup, name + "@" + space);
            benchmark.addExperimentParameter("b_max", "REAL", std::to_string(problem.bMax));
            benchmark.addExperimentParameter("r", "REAL", std::to_string(problem.radius));
            for (const auto &plannerName : names)
            {
                auto planner = registry.planners().get(plannerName)(context.setup->getSpaceInformation());
                planners::configurePlanner(*planner, problem, context);
                benchmark.addPlanner(planner);
            }
            auto *atlasSpace = dynamic_cast<ompl::base::AtlasStateSpace *>(context.setup->getStateSpace().get());
            double cpuStart = 0.0;
            benchmark.setPreRunEvent([atlasSpace, &cpuStart](const ompl::base::PlannerPtr &) {
                if (atlasSpace)
                    atlasSpace->clear();  // keeps the anchors at start and goal
                cpuStart = processSeconds();
            });
            benchmark.setPostRunEvent([&](const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run) {
                run["cpu time REAL"] = std::to_string(processSeconds() - cpuStart);
                std::size_t charts = atlasSpace ? atlasSpace->getChartCount() : 0;
                bool noPath = false;
                if (const auto *atlas = dynamic_cast<const planners::AtlasPlanner *>(planner.get()))
                {
                    charts = atlas->atlas() ? atlas->atlas()->chartCount() : 0;
                    noPath = atlas->noPathProved();
                }
                run["charts INTEGER"] = std::to_string(charts);
                run["no path BOOLEAN"] = noPath ? "1" : "0";
                const auto pdef = planner->getProblemDefinition();
                if (pdef->hasExactSolution())
                {
                    // OMPL's raw paths are sparse: measure the dense geodesic (ours is dense already).
                    ompl::geometric::PathGeometric path(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
                    path.interpolate();
                    run["dense length REAL"] = std::to_string(path.length());
                }
            });
            // Benchmark prints the space's sanity checks, whose Jacobian test compares with OMPL's
            // numerical Jacobian to the projection tolerance (1e-10 here) and always "fails":
            // keep the log quiet while it runs (our Jacobian is tested against central differences).
            const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            benchmark.benchmark(request);
            ompl::msg::setLogLevel(level);
            if (!logDir.empty())
                benchmark.saveResultsToFile((logDir + "/" + name + "@" + space + ".log").c_str());

            for (const auto &p : benchmark.getRecordedExperimentData().planners)
            {
                std::vector<double> time, cpu, charts, length;
                int solved = 0, noPath = 0;
                for (const auto &run : p.runs)
                {
                    const bool ok = run.count("solved BOOLEAN") && run.at("solved BOOLEAN") == "1" &&
                                    run.count("status ENUM") &&
                                    run.at("status ENUM") == std::to_string(ompl::base::PlannerStatus::EXACT_SOLUTION);
                    solved += ok;
                    noPath += run.count("no path BOOLEAN") && run.at("no path BOOLEAN") == "1";
                    time.push_back(std::stod(run.at("time REAL")));
                    cpu.push_back(std::stod(run.at("cpu time REAL")));
                    charts.push_back(std::stod(run.at("charts INTEGER")));
                    if (ok && run.count("dense length REAL"))
                        length.push_back(std::stod(run.at("dense length REAL")));
                }
                std::cout << std::left << std::setw(24) << name << std::setw(34) << (p.name + "@" + space) << std::right
                          << std::setw(5) << solved << "/" << std::setw(3) << p.runs.size() << std::setw(6) << noPath
                          << std::fixed << std::setprecision(4) << std::setw(11) << median(time) << std::setw(10)
                          << median(cpu) << std::setw(9)
                          << std::setprecision(0) << median(charts) << std::setprecision(3) << std::setw(10)
                          << median(length) << "\n"
                          << std::flush;
            }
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
        const double cpu = processSeconds();
        const auto status = context.setup->solve(timeLimit);
        std::cout << std::left << std::setw(24) << name << "full atlas: " << ompl::base::PlannerStatus(status).asString()
                  << ", " << planner->atlas()->chartCount() << " charts in " << std::setprecision(3)
                  << context.setup->getLastPlanComputationTime() << " s (cpu " << processSeconds() - cpu << " s)";
        if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
        {
            // Re-query: the same start and goal, answered by a graph search on the chart graph.
            context.setup->getProblemDefinition()->clearSolutionPaths();
            const ompl::time::point begin = ompl::time::now();
            const auto again = context.setup->solve(timeLimit);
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
              << "solved" << std::setw(6) << "none" << std::setw(11) << "median s" << std::setw(10) << "cpu s" << std::setw(9) << "charts"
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
    return 0;
}
