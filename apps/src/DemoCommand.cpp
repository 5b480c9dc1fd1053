// `singularis demo`: a singularity set, a singularity-free path around it, and one picture of both.
#include <filesystem>
#include <iostream>

#include <boost/program_options.hpp>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "CommandLine.h"
#include "Commands.h"
#include "InterruptWatcher.h"
#include "OutputFile.h"
#include "PlanCommand.h"
#include "PortraitProjection.h"
#include "SingularitiesCommand.h"
#include "singularis/mechanisms/MechanismFile.h"
#include "singularis/planners/PlanningProblem.h"

namespace po = boost::program_options;

namespace singularis::apps
{
    namespace
    {
        /** The set a problem keeps away from: forward for `avoid: forward | both`, inverse for
            `avoid: inverse`; without avoidance, forward when the mechanism has inputs. */
        mechanisms::SingularitySet watchedSet(const planners::PlanningProblem &problem)
        {
            if (problem.avoid)
                return *problem.avoid == state_spaces::Avoid::Inverse ? mechanisms::SingularitySet::Inverse
                                                                      : mechanisms::SingularitySet::Forward;
            return problem.file.formulation->hasInputs() ? mechanisms::SingularitySet::Forward
                                                         : mechanisms::SingularitySet::Inverse;
        }
    }

    int demoCommand(const std::vector<std::string> &args)
    {
        const std::string bundled = std::string(SINGULARIS_MODELS_DIR) + "/sinusoid-plan.yaml";
        const char *usage = "usage: singularis demo [--problem PROBLEM.yaml] [--sigma S] [--time-limit T] [--threads N] "
                            "[--out-dir DIR]";
        po::options_description options("singularis demo");
        options.add_options()("problem", po::value<std::string>()->default_value(bundled), "planning problem")(
            "sigma", po::value<double>()->default_value(0.05), "box size of the singularity set")(
            "time-limit", po::value<double>()->default_value(120.0), "seconds for each of the two computations")(
            "threads", po::value<int>()->default_value(1), "solver threads")(
            "out-dir", po::value<std::string>()->default_value("singularis-demo"), "where the files go");
        const po::variables_map vm = parseCommandLine(args, options, nullptr, usage);
        const double sigma = vm["sigma"].as<double>(), timeLimit = vm["time-limit"].as<double>();
        if (!(sigma > 0.0))
            throw UsageError{std::string("--sigma must be positive\n") + usage};
        if (!(timeLimit > 0.0))
            throw UsageError{std::string("--time-limit must be positive\n") + usage};
        if (vm["threads"].as<int>() < 1)
            throw UsageError{std::string("--threads must be at least 1\n") + usage};
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(1);
        const planners::PlanningProblem problem = planners::loadPlanningProblem(vm["problem"].as<std::string>());
        const mechanisms::Formulation &f = *problem.file.formulation;

        // The output folder, after the input (a bad problem file leaves no folder behind) and
        // before the computation.
        const std::filesystem::path dir = vm["out-dir"].as<std::string>();
        createFolder(dir.string());
        checkWritable((dir / "path.json").string());

        // 1. The watched singularity set on the problem's slice (its `fixed` coordinates), Sect. 3.3.
        const mechanisms::SingularitySet set = watchedSet(problem);
        mechanisms::SingularitySystemOptions systemOptions;
        systemOptions.extraEquations = f.fixingEquations(problem.fixed);
        systemOptions.extraInequalities = f.fixingBranches(problem.fixed);
        const mechanisms::SingularitySystem system = mechanisms::buildSingularitySystem(f, set, systemOptions);
        solver::BranchAndPruneOptions solverOptions;
        solverOptions.sigma = sigma;
        solverOptions.threads = static_cast<unsigned>(vm["threads"].as<int>());
        solverOptions.timeLimit = timeLimit;
        solverOptions.progress = [](const solver::SolverStats &s, long pending) {
            std::cerr << "singularities: boxes processed " << s.boxesProcessed << ", pending " << pending
                      << ", solution boxes " << s.solutionBoxes << ", " << s.timeSeconds << " s\n";
        };
        std::cerr << "demo: " << toString(set) << " singularities of " << problem.file.name << " (" << system.description
                  << "), sigma " << sigma << "\n";
        const InterruptWatcher watcher;  // Ctrl-C stops either computation; what was found is written
        solverOptions.interrupt = &watcher.flag();
        const solver::BoxSet boxes = solver::branchAndPrune(system.system, solverOptions);
        std::cerr << "demo: " << boxes.boxes.size() << " solution boxes in " << boxes.stats.timeSeconds << " s"
                  << (boxes.stats.complete ? "" : " (stopped by a limit or Ctrl-C: incomplete)") << "\n";

        // 2. A path that keeps away from it (ch. 5).
        const PlanRun run = runPlanner(problem, problem.planner, timeLimit, &watcher.flag());

        // 3. Both on the plotted coordinates.
        std::vector<std::string> plot = problem.plot;
        if (plot.empty())
            plot = f.outputNames().size() >= 2 ? f.outputNames() : f.inputNames();
        plot.resize(2);
        const PortraitProjection projection(f, system.system, plot);
        std::vector<ProjectedBox> projected;
        for (const auto &b : boxes.boxes)
            projection.project(b.box, projected);

        const bool interrupted = watcher.flag();
        const std::string boxesText = boxesJson(system, boxes, solverOptions, interrupted).dump(1) + "\n";
        const std::string pathText = planJson(problem, run.context, run.report).dump(2) + "\n";
        const std::string svgText = planSvg(problem, run.context, run.report, run.atlas(), projected);
        writeAllAtomically({{(dir / "singularities.json").string(), boxesText},
                            {(dir / "path.json").string(), pathText},
                            {(dir / "demo.svg").string(), svgText}});
        std::cout << problem.file.name << ": " << boxes.boxes.size() << " " << toString(set)
                  << " singularity boxes (sigma " << sigma << "), path " << run.report.status << " with "
                  << run.report.planner << " (" << run.report.charts << " charts, " << run.report.states.size()
                  << " states, " << run.report.seconds << " s)\n"
                  << "wrote " << (dir / "singularities.json").string() << ", " << (dir / "path.json").string() << ", "
                  << (dir / "demo.svg").string() << "\n";
        return interrupted ? 130 : run.report.status == "solved" ? 0 : 1;
    }
}
