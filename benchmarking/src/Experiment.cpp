#include "singularis/benchmarking/Experiment.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <ctime>
#include <unistd.h>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/constraint/AtlasStateSpace.h>
#include <ompl/config.h>
#include <ompl/util/Time.h>
#include <ompl/util/Console.h>

#include "singularis/benchmarking/PathVerification.h"
#include "singularis/plugins/ValidityCheckers.h"
#include "singularis/planners/AtlasPlanner.h"

namespace singularis::benchmarking
{
    namespace
    {
        std::string real(double v)
        {
            // The statistics script stores REAL columns as SQLite reals: keep non-finite values out.
            return std::isfinite(v) ? std::to_string(v) : "0";
        }
    }

    double processSeconds()
    {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }

    bool ownsItsAtlas(const std::string &planner)
    {
        return planner.rfind("atlas_", 0) == 0;
    }

    Experiment makeExperiment(const std::string &name, std::shared_ptr<const planners::PlanningProblem> problem,
                              const std::string &space, const plugins::PluginRegistry &registry)
    {
        Experiment e;
        e.name = name;
        e.space = space;
        e.context = registry.spaces().get(space)(*problem);
        plugins::installValidityCheckers(e.context, *problem, registry);  // the file's `validity:` list
        e.problem = std::move(problem);
        return e;
    }

    void addPlanner(Experiment &experiment, const plugins::PluginRegistry &registry, const std::string &planner,
                    const std::string &label, const std::vector<planners::PlannerParameter> &parameters,
                    const std::string &file)
    {
        ompl::base::PlannerPtr p = registry.planners().get(planner)(experiment.context.setup->getSpaceInformation());
        planners::configurePlanner(*p, *experiment.problem, experiment.context);
        planners::setPlannerParameters(*p, parameters, file);
        if (!label.empty())
            p->setName(label);
        experiment.planners.push_back(std::move(p));
    }

    std::vector<Experiment> makeExperiments(const BenchmarkConfig &config, const plugins::PluginRegistry &registry)
    {
        const auto problem = std::make_shared<const planners::PlanningProblem>(
            planners::loadPlanningProblem(config.world, config.overrides));
        const std::vector<std::string> spaces = config.spaces.empty() ? std::vector<std::string>{problem->space} : config.spaces;
        std::vector<Experiment> experiments;
        auto experiment = [&](const std::string &space) -> Experiment & {
            for (Experiment &e : experiments)
                if (e.space == space)
                    return e;
            experiments.push_back(makeExperiment(config.name + "@" + space, problem, space, registry));
            return experiments.back();
        };
        for (const PlannerInstance &p : config.planners)
            for (const std::string &space : ownsItsAtlas(p.planner) ? std::vector<std::string>{"projected"} : spaces)
                addPlanner(experiment(space), registry, p.planner, p.label, p.parameters, config.file);
        return experiments;
    }

    ExperimentResult runExperiment(Experiment &experiment, const ompl::tools::Benchmark::Request &request,
                                   const std::string &logPath, const RunObserver &observer)
    {
        const planners::PlanningProblem &problem = *experiment.problem;
        const planners::PlanningContext &context = experiment.context;
        ompl::tools::Benchmark benchmark(*context.setup, experiment.name);
        benchmark.addExperimentParameter("b_max", "REAL", std::to_string(problem.bMax));
        benchmark.addExperimentParameter("r", "REAL", std::to_string(problem.radius));
        benchmark.addExperimentParameter("delta", "REAL", std::to_string(problem.delta));
        // Benchmark sets up every planner on the one problem definition before the first run, and
        // some setups install an objective there when it has none (BITstar, path length with a
        // threshold no path meets): a PRM set up after it would then optimise for its whole time.
        // So each planner is set up here on the problem as the file gives it, and runs with the
        // objective its own setup saw or installed.
        const ompl::base::ProblemDefinitionPtr pdef = context.setup->getProblemDefinition();
        const ompl::base::OptimizationObjectivePtr given = pdef->getOptimizationObjective();
        if (!context.setup->getSpaceInformation()->isSetup())
            context.setup->getSpaceInformation()->setup();
        std::map<const ompl::base::Planner *, ompl::base::OptimizationObjectivePtr> objectives;
        for (const auto &planner : experiment.planners)
        {
            pdef->setOptimizationObjective(given);
            planner->setProblemDefinition(pdef);
            planner->setup();
            objectives[planner.get()] = pdef->getOptimizationObjective();
            benchmark.addPlanner(planner);
        }
        pdef->setOptimizationObjective(given);
        benchmark.setPlannerSwitchEvent([pdef, objectives](const ompl::base::PlannerPtr &planner) {
            pdef->setOptimizationObjective(objectives.at(planner.get()));
        });

        ExperimentResult result;
        auto *atlasSpace = dynamic_cast<ompl::base::AtlasStateSpace *>(context.setup->getStateSpace().get());
        double cpuStart = 0.0;
        std::map<std::string, unsigned> runs;  // runs finished per planner
        const std::shared_ptr<state_spaces::MechanismConstraint> constraint = context.constraint;
        benchmark.setPreRunEvent([atlasSpace, &cpuStart, constraint, &request](const ompl::base::PlannerPtr &) {
            if (atlasSpace)
                atlasSpace->clear();  // keeps the anchors at start and goal
            cpuStart = processSeconds();
            // The run's time limit also ends OMPL's geodesic walks (see planners::solveUntil).
            const ompl::time::point deadline = ompl::time::now() + ompl::time::seconds(request.maxTime);
            constraint->setProjectionStop([deadline] { return ompl::time::now() > deadline; });
        });
        benchmark.setPostRunEvent([&](const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run) {
            constraint->setProjectionStop({});
            run["cpu time REAL"] = real(processSeconds() - cpuStart);
            std::size_t charts = atlasSpace ? atlasSpace->getChartCount() : 0;
            bool noPath = false;
            const auto *atlas = dynamic_cast<const planners::AtlasPlanner *>(planner.get());
            if (atlas)
            {
                charts = atlas->atlas() ? atlas->atlas()->chartCount() : 0;
                noPath = atlas->noPathProved();
                run["search time REAL"] = real(atlas->searchSeconds());
                run["solve time REAL"] = real(atlas->solveSeconds());
            }
            run["charts INTEGER"] = std::to_string(charts);
            run["no_path_proved BOOLEAN"] = noPath ? "1" : "0";
            const std::string name = "geometric_" + planner->getName();
            const unsigned index = runs[name]++;
            const auto pdef = planner->getProblemDefinition();
            PathCheck check;
            if (pdef->hasExactSolution())
            {
                // OMPL's raw (or simplified) paths are sparse: check and measure the dense geodesic,
                // states at most δ apart. On a path that is dense already, the constrained space's
                // interpolation returns an end of each short geodesic: those repeats are dropped.
                ompl::geometric::PathGeometric path(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
                path.interpolate();
                RunPath dense{name, index, path.length(), {}};
                for (const ompl::base::State *s : path.getStates())
                {
                    const auto &x = *s->as<ompl::base::ConstrainedStateSpace::StateType>();
                    if (dense.states.empty() || x != dense.states.back())
                        dense.states.emplace_back(x);
                }
                const auto *goal = pdef->getGoal()->as<ompl::base::GoalRegion>();
                check = verifyPath(problem, context, dense.states, goal->getThreshold() + 1e-6);
                run["dense length REAL"] = real(dense.length);
                run["min_abs_det_Ly REAL"] = real(check.minAbsDetLy);
                run["residual_max REAL"] = real(check.residualMax);
                for (Eigen::VectorXd &x : dense.states)
                    x = context.constraint->expandedState(x);
                result.paths.push_back(std::move(dense));
            }
            run["path_verified BOOLEAN"] = check.verified ? "1" : "0";
            if (observer)
                observer(experiment.name, name, index, run);
        });
        // Benchmark prints the space's sanity checks, whose Jacobian test compares with OMPL's
        // numerical Jacobian to the projection tolerance (1e-10 here) and always "fails":
        // keep the log quiet while it runs (our Jacobian is tested against central differences).
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        benchmark.benchmark(request);
        ompl::msg::setLogLevel(level);
        result.data = benchmark.getRecordedExperimentData();

        if (!logPath.empty())
        {
            const std::string temporary = logPath + ".tmp." + std::to_string(getpid());
            std::error_code error;
            // Our own stream: OMPL's saveResultsToFile() falls back to a default file in the
            // working folder when the path cannot be opened.
            {
                std::ostringstream text;
                std::ofstream out(temporary);
                if (!out || !benchmark.saveResultsToStream(text))
                    error = std::make_error_code(std::errc::io_error);
                // Debian's OMPL has an empty OMPL_VERSION: its statistics script then stores the
                // version "OMPL version". The version numbers are there.
                std::string log = text.str();
                const std::string empty = "OMPL version \n";
                if (log.rfind(empty, 0) == 0)
                    log.replace(0, empty.size(), "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." +
                                                     std::to_string(OMPL_MINOR_VERSION) + "." +
                                                     std::to_string(OMPL_PATCH_VERSION) + "\n");
                if (!error && !(out << log && out.flush()))
                    error = std::make_error_code(std::errc::io_error);
            }
            if (!error)
                std::filesystem::rename(temporary, logPath, error);
            if (error)
            {
                std::error_code ignored;
                std::filesystem::remove(temporary, ignored);
                throw std::runtime_error("cannot write '" + logPath + "': " + error.message());
            }
        }
        return result;
    }
}
