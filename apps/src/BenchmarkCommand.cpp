// `singularis benchmark CONFIG` and `singularis competition DIR`: planners × problems through
// ompl::tools::Benchmark, .log files for ompl_benchmark_statistics and Planner Arena.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/algorithm/string/classification.hpp>
#include <boost/algorithm/string/split.hpp>
#include <boost/program_options.hpp>
#include <yaml-cpp/yaml.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "CommandLine.h"
#include "Commands.h"
#include "OutputFile.h"
#include "singularis/benchmarking/BenchmarkConfig.h"
#include "singularis/benchmarking/Experiment.h"
#include "singularis/benchmarking/Summary.h"
#include "singularis/mechanisms/HexapodFile.h"
#include "singularis/mechanisms/YamlReader.h"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace singularis::apps
{
    namespace
    {
        using benchmarking::Experiment;

        /** The built-in plugins, those of SINGULARIS_PLUGIN_PATH, then those of each --plugin-dir. */
        plugins::PluginRegistry pluginRegistry(const std::vector<std::string> &directories)
        {
            plugins::PluginRegistry registry = plugins::builtinPlugins();
            try
            {
                if (const char *path = std::getenv("SINGULARIS_PLUGIN_PATH"))
                    registry.loadPluginPath(path);
                for (const auto &d : directories)
                    registry.loadPlugins(d);
            }
            catch (const std::exception &e)
            {
                throw UsageError{e.what()};
            }
            return registry;
        }

        benchmarking::RunObserver progress(unsigned runCount, bool quiet)
        {
            if (quiet)
                return {};
            return [runCount](const std::string &experiment, const std::string &planner, unsigned run,
                              const ompl::tools::Benchmark::RunProperties &p) {
                auto property = [&p](const std::string &key) {
                    const auto it = p.find(key);
                    return it == p.end() ? std::string("?") : it->second;
                };
                const bool solved = property("status ENUM") == std::to_string(ompl::base::PlannerStatus::EXACT_SOLUTION);
                std::cerr << "benchmark: " << experiment << " " << planner << " run " << run + 1 << "/" << runCount << ": "
                          << (solved ? "solved" : "not solved") << " in " << property("time REAL") << " s"
                          << (solved ? (property("path_verified BOOLEAN") == "1" ? ", path verified" : ", path NOT verified") : "")
                          << "\n";
            };
        }

        void printSummary(const std::string &experiment, const ompl::tools::Benchmark::CompleteExperiment &data)
        {
            for (const auto &s : benchmarking::summarize(data))
                std::cout << std::left << std::setw(34) << experiment << std::setw(30) << s.planner << std::right
                          << std::setw(4) << s.solved << "/" << std::setw(3) << s.runs << std::setw(9) << s.verified
                          << std::setw(7) << s.noPathProved << std::fixed << std::setprecision(4) << std::setw(11)
                          << s.medianTime << std::setw(10) << s.medianLength << std::defaultfloat << std::setprecision(4)
                          << std::setw(12) << s.minClearance << "\n"
                          << std::flush;
        }

        void printHeader()
        {
            std::cout << std::left << std::setw(34) << "experiment" << std::setw(30) << "planner" << std::right
                      << std::setw(8) << "solved" << std::setw(9) << "verified" << std::setw(7) << "none" << std::setw(11)
                      << "median s" << std::setw(10) << "length" << std::setw(12) << "min|detLy|" << "\n";
        }

        /** A YAML file with a `planning:` section; unreadable or malformed files count too, so
            that the problem loader reports them. */
        bool isPlanningProblem(const fs::path &file)
        {
            try
            {
                const YAML::Node root = YAML::LoadFile(file.string());
                return !root.IsMap() || root["planning"];
            }
            catch (const YAML::Exception &)
            {
                return true;
            }
        }

        /** OUTPUT, or OUTPUT with -SPACE before its extension when a config has several spaces. */
        std::string logPath(const std::string &output, const Experiment &e, std::size_t experiments)
        {
            if (experiments == 1)
                return output;
            const fs::path p(output);
            return (p.parent_path() / (p.stem().string() + "-" + e.space + (p.has_extension() ? p.extension().string() : ".log")))
                .string();
        }

        /** Writes the states of solved runs, one per line (OMPL's printAsMatrix layout). */
        void savePaths(const benchmarking::ExperimentResult &result, benchmarking::SavePaths which, const std::string &log,
                       const std::string &experiment)
        {
            if (which == benchmarking::SavePaths::None || result.paths.empty())
                return;
            const fs::path folder = fs::path(log).replace_extension(".paths");
            createFolder(folder.string());
            for (const auto &path : result.paths)
            {
                if (which == benchmarking::SavePaths::Shortest)
                {
                    // The first of the shortest: a deterministic planner gives equal lengths.
                    bool shortest = true;
                    for (const auto &other : result.paths)
                        shortest = shortest && !(other.planner == path.planner &&
                                                 (other.length < path.length || (other.length == path.length && other.run < path.run)));
                    if (!shortest)
                        continue;
                }
                std::ostringstream text;
                text << std::setprecision(17);
                for (const auto &x : path.states)
                {
                    for (Eigen::Index i = 0; i < x.size(); ++i)
                        text << (i ? " " : "") << x[i];
                    text << "\n";
                }
                writeAtomically((folder / (experiment + "-" + path.planner + "-" + std::to_string(path.run) + ".txt")).string(),
                                text.str());
            }
        }
    }

    int benchmarkCommand(const std::vector<std::string> &args)
    {
        const std::string usage = "usage: singularis benchmark CONFIG.cfg|CONFIG.yaml [--plugin-dir DIR]... "
                                  "[--run-count N] [--time-limit T] [--output LOG] [--quiet]";
        po::options_description options("singularis benchmark");
        options.add_options()("config", po::value<std::string>()->required(), "benchmark config")(
            "plugin-dir", po::value<std::vector<std::string>>()->default_value({}, ""), "folder of plugins (*.so)")(
            "run-count", po::value<long long>(), "runs per planner (overrides the config)")(
            "time-limit", po::value<double>(), "seconds per run (overrides the config)")(
            "output", po::value<std::string>(), "log file (overrides the config)")("quiet", "no progress");
        const po::variables_map vm = parseCommandLine(args, options, "config", usage);
        const plugins::PluginRegistry registry = pluginRegistry(vm["plugin-dir"].as<std::vector<std::string>>());
        benchmarking::BenchmarkConfig config = benchmarking::loadBenchmarkConfig(vm["config"].as<std::string>(), registry);
        if (vm.count("run-count"))
            config.runCount = positiveInteger(vm, "run-count", usage);
        if (vm.count("time-limit"))
            config.timeLimit = vm["time-limit"].as<double>();
        if (vm.count("output"))
        {
            config.output = vm["output"].as<std::string>();
            if (config.output.empty())
                throw UsageError{"--output needs a log file name\n" + usage};
        }
        if (fs::is_directory(config.output))  // with several spaces its name would get -SPACE.log
            throw UsageError{"cannot write the log '" + config.output + "': it is a folder"};
        if (!(config.timeLimit > 0.0) || !std::isfinite(config.timeLimit))  // as the config's time_limit
            throw UsageError{"--time-limit must be a positive, finite number of seconds\n" + usage};

        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        ompl::RNG::setSeed(config.seed);  // before any planner draws a number
        std::vector<Experiment> experiments = benchmarking::makeExperiments(config, registry);
        for (const auto &e : experiments)
            checkWritable(logPath(config.output, e, experiments.size()));

        const ompl::tools::Benchmark::Request request(config.timeLimit, config.memLimit, config.runCount, 0.05, false,
                                                      false, config.simplify);
        printHeader();
        for (Experiment &e : experiments)
        {
            const std::string log = logPath(config.output, e, experiments.size());
            if (!vm.count("quiet"))
                std::cerr << "benchmark: " << e.name << ", " << e.planners.size() << " planners x " << config.runCount
                          << " runs, " << config.timeLimit << " s each -> " << log << "\n";
            benchmarking::ExperimentResult result;
            try
            {
                result = benchmarking::runExperiment(e, request, log, progress(config.runCount, vm.count("quiet")));
            }
            catch (const std::runtime_error &error)
            {
                throw UsageError{error.what()};
            }
            savePaths(result, config.savePaths, log, e.name);
            printSummary(e.name, result.data);
        }
        return 0;
    }

    namespace
    {
        std::string readFile(const std::string &path)
        {
            std::ifstream in(path);
            return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        }

        /** The settings a log of OMPL's Benchmark was run with, and whether it is complete: its
            "N planners" line and N blocks, each ended by the line ".". */
        struct LogHeader
        {
            bool complete = false;
            std::optional<double> seed, seconds, runs;
        };

        LogHeader readLogHeader(const std::string &path)
        {
            std::ifstream in(path);
            LogHeader h;
            long planners = -1, ends = 0;
            std::string line, last;
            const auto valueBefore = [&line](const std::string &suffix) -> std::optional<double> {
                if (line.size() <= suffix.size() || line.compare(line.size() - suffix.size(), suffix.size(), suffix) != 0)
                    return std::nullopt;
                char *end = nullptr;
                const double v = std::strtod(line.c_str(), &end);
                return end == line.c_str() + (line.size() - suffix.size()) ? std::optional<double>(v) : std::nullopt;
            };
            while (std::getline(in, line))
            {
                if (line == ".")
                    ++ends;
                else if (const auto n = valueBefore(" planners"))
                    planners = static_cast<long>(*n);
                else if (const auto v = valueBefore(" is the random seed"))
                    h.seed = v;
                else if (const auto t = valueBefore(" seconds per run"))
                    h.seconds = t;
                else if (const auto r = valueBefore(" runs per planner"))
                    h.runs = r;
                if (line.find_first_not_of(" \t\r") != std::string::npos)
                    last = line;
            }
            h.complete = planners >= 0 && ends == planners && last == ".";
            return h;
        }

        /** Every log of the competition folder (finished earlier or now) through report.py: one
            Planner Arena db, DIR/competition.db, and the ranked table, DIR/ranking.md, also printed. */
        int competitionReport(const fs::path &out, bool quiet)
        {
            const std::string script = SINGULARIS_REPORT_SCRIPT;
            std::vector<std::string> argv = {"python3", script};
            for (const auto &entry : fs::directory_iterator(out))
                if (entry.path().extension() == ".log")
                    argv.push_back(entry.path().string());
            std::sort(argv.begin() + 2, argv.end());
            if (argv.size() == 2)
                throw UsageError{"no .log file in '" + out.string() + "'"};
            const std::string db = (out / "competition.db").string(), table = (out / "ranking.md").string();
            for (const std::string &a : {std::string("--db"), db, std::string("--markdown"), table, std::string("--rank")})
                argv.push_back(a);
            std::vector<char *> raw;
            for (auto &a : argv)
                raw.push_back(a.data());
            raw.push_back(nullptr);
            if (!quiet)
                std::cerr << "competition: " << argv.size() - 7 << " logs -> " << db << ", " << table << "\n";
            pid_t child = 0;
            int status = 0;
            if (posix_spawnp(&child, "python3", nullptr, nullptr, raw.data(), environ) != 0 ||
                waitpid(child, &status, 0) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
            {
                std::cerr << "competition: " << script << " failed; the logs are in " << out.string() << "\n";
                return 1;
            }
            std::cout << "\n" << readFile(table);
            return 0;
        }
    }

    int competitionCommand(const std::vector<std::string> &args)
    {
        const std::string usage = "usage: singularis competition PROBLEM_DIR --planners P[@SPACE],... --out DIR "
                                  "[--run-count N] [--time-limit T] [--seed S] [--plugin-dir DIR]... [--no-report] [--quiet]";
        po::options_description options("singularis competition");
        options.add_options()("problems", po::value<std::string>()->required(), "folder of YAML problem files")(
            "planners", po::value<std::string>()->required(), "planners, NAME or NAME@SPACE")(
            "out", po::value<std::string>()->required(), "folder of the logs")(
            "run-count", po::value<long long>()->default_value(5), "runs per planner")(
            "time-limit", po::value<double>()->default_value(10.0), "seconds per run")(
            "seed", po::value<long long>()->default_value(1), "OMPL's random seed")(
            "plugin-dir", po::value<std::vector<std::string>>()->default_value({}, ""), "folder of plugins (*.so)")(
            "no-report", "only the logs: no competition.db and ranking.md")("quiet", "no progress");
        const po::variables_map vm = parseCommandLine(args, options, "problems", usage);
        const unsigned runCount = positiveInteger(vm, "run-count", usage);
        const unsigned seed = positiveInteger(vm, "seed", usage);
        const double timeLimit = vm["time-limit"].as<double>();
        if (!(timeLimit > 0.0) || !std::isfinite(timeLimit))
            throw UsageError{"--time-limit must be a positive, finite number of seconds\n" + usage};
        const plugins::PluginRegistry registry = pluginRegistry(vm["plugin-dir"].as<std::vector<std::string>>());
        const fs::path folder = vm["problems"].as<std::string>(), out = vm["out"].as<std::string>();
        if (!fs::is_directory(folder))
            throw UsageError{"no problem folder '" + folder.string() + "'\n" + usage};
        std::error_code status;
        if (fs::exists(out, status) && !fs::is_directory(out, status))
            throw UsageError{"--out '" + out.string() + "' exists and is not a folder\n" + usage};
        std::vector<fs::path> files;
        std::size_t hexapods = 0;
        for (const auto &entry : fs::directory_iterator(folder))
            if (entry.is_regular_file() && entry.path().extension() == ".yaml" && isPlanningProblem(entry.path()))
            {
                if (mechanisms::isHexapodFile(entry.path().string()))
                    ++hexapods;  // planned by `plan` (book ch. 6), not by OMPL's Benchmark
                else
                    files.push_back(entry.path());
            }
        std::sort(files.begin(), files.end());
        if (files.empty())
            throw UsageError{"no .yaml mechanism problem file (with a 'planning' section) in '" + folder.string() + "'" +
                             (hexapods ? " (hexapod problems are planned by 'plan' only)" : "")};
        if (hexapods && !vm.count("quiet"))
            std::cerr << "competition: " << hexapods << " hexapod problem(s) in '" << folder.string()
                      << "' skipped: hexapods are planned by 'plan' only\n";

        // (planner, space) pairs; everything is checked before the first run.
        std::vector<std::pair<std::string, std::string>> entrants;
        std::vector<std::string> items;  // an empty item, also after a last ',', is an error
        if (!vm["planners"].as<std::string>().empty())
            boost::algorithm::split(items, vm["planners"].as<std::string>(), boost::algorithm::is_any_of(","));
        for (const std::string &item : items)
        {
            if (item.empty())
                throw UsageError{"--planners has an empty item in '" + vm["planners"].as<std::string>() + "'\n" + usage};
            const auto at = item.find('@');
            const std::string name = registry.planners().match(item.substr(0, at));  // as in configs: any letter case
            const std::string space = at == std::string::npos ? "" : item.substr(at + 1);
            if (name.empty())
                throw UsageError{"unknown planner '" + item.substr(0, at) + "' (known: " + mechanisms::joinNames(registry.planners().names()) + ")"};
            if (!space.empty() && !registry.spaces().has(space))
                throw UsageError{"unknown state space '" + space + "' (known: " + mechanisms::joinNames(registry.spaces().names()) + ")"};
            entrants.emplace_back(name, benchmarking::ownsItsAtlas(name) ? "projected" : space);
            if (std::count(entrants.begin(), entrants.end(), entrants.back()) > 1)
                throw UsageError{"--planners gives '" + item + "' twice"};
        }
        if (entrants.empty())
            throw UsageError{"--planners is empty\n" + usage};
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        ompl::RNG::setSeed(seed);
        struct Entry
        {
            Experiment experiment;
            std::string log;
        };
        std::vector<Entry> pending;
        for (const auto &file : files)
        {
            const auto problem = std::make_shared<const planners::PlanningProblem>(planners::loadPlanningProblem(file.string()));
            for (const auto &[name, requested] : entrants)
            {
                const std::string space = requested.empty() ? problem->space : requested;
                const std::string experiment = file.stem().string() + "@" + space;
                const std::string log = (out / (experiment + "@" + name + ".log")).string();
                if (fs::exists(log))
                {
                    // A finished log is kept when it was run as this call asks; one cut short (a
                    // killed run, a full disk) is run again.
                    const LogHeader h = fs::is_regular_file(log) ? readLogHeader(log) : LogHeader{};
                    if (h.complete)
                    {
                        const auto same = [](const std::optional<double> &a, double b) {
                            return a && std::abs(*a - b) <= 1e-5 * std::abs(b);
                        };
                        if (!same(h.seed, seed) || !same(h.seconds, timeLimit) || !same(h.runs, runCount))
                            throw UsageError{"'" + log + "' was run with other settings (" + (h.runs ? std::to_string(long(*h.runs)) : "?") +
                                             " runs, " + (h.seconds ? std::to_string(*h.seconds) : "?") + " s, seed " +
                                             (h.seed ? std::to_string(long(*h.seed)) : "?") +
                                             "): its ranking would mix them with this call's; give another --out folder, "
                                             "the same --run-count, --time-limit and --seed, or remove the log"};
                        if (!vm.count("quiet"))
                            std::cerr << "competition: " << log << " exists, skipped\n";
                        continue;
                    }
                    if (!fs::is_regular_file(log))
                        throw UsageError{"'" + log + "' is not a file"};
                    if (!vm.count("quiet"))
                        std::cerr << "competition: " << log << " is incomplete, run again\n";
                }
                Entry entry{benchmarking::makeExperiment(experiment, problem, space, registry), log};
                benchmarking::addPlanner(entry.experiment, registry, name);
                pending.push_back(std::move(entry));
            }
        }
        createFolder(out.string());
        // No simplification: the planners' own paths are compared, as in benchmarks/configs.
        const ompl::tools::Benchmark::Request request(timeLimit, 4096.0, runCount, 0.05, false, false, false);
        printHeader();
        for (Entry &entry : pending)
        {
            benchmarking::ExperimentResult result;
            try
            {
                result = benchmarking::runExperiment(entry.experiment, request, entry.log, progress(runCount, vm.count("quiet")));
            }
            catch (const std::runtime_error &error)
            {
                throw UsageError{error.what()};
            }
            printSummary(entry.experiment.name, result.data);
        }
        return vm.count("no-report") ? 0 : competitionReport(out, vm.count("quiet") > 0);
    }
}
