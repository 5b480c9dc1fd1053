#include "HexapodPlanCommand.h"

#include <iostream>

#include <ompl/base/spaces/constraint/ConstrainedStateSpace.h>

#include "Commands.h"
#include "InterruptWatcher.h"
#include "OutputFile.h"
#include "PlanCommand.h"
#include "PlanPlot.h"
#include "singularis/benchmarking/Experiment.h"
#include "singularis/mechanisms/WrenchFeasibility.h"
#include "singularis/planners/HexapodPlanning.h"
#include "singularis/plugins/PluginRegistry.h"

namespace singularis::apps
{
    namespace
    {
        planners::ConstrainedSpaceType spaceType(const std::string &name)
        {
            if (name == "atlas")
                return planners::ConstrainedSpaceType::Atlas;
            if (name == "tangent_bundle")
                return planners::ConstrainedSpaceType::TangentBundle;
            return planners::ConstrainedSpaceType::Projected;
        }
    }

    HexapodPlanRun prepareHexapodPlanner(const planners::HexapodPlanningProblem &problem, const std::string &plannerName)
    {
        const std::string registered = registeredPlannerName(plannerName);
        const plugins::PluginRegistry registry = plugins::builtinPlugins();
        if (const std::string message = unknownPlannerMessage(plannerName); !message.empty())
            throw UsageError{message};
        HexapodPlanRun run{planners::makeHexapodPlanningContext(
                               problem, spaceType(benchmarking::ownsItsAtlas(registered) ? "projected" : problem.space)),
                           nullptr};
        run.planner = registry.planners().get(registered)(run.context.setup->getSpaceInformation());
        planners::configureHexapodPlanner(*run.planner, problem);
        return run;
    }

    int planHexapod(const std::string &file, const std::optional<std::string> &plannerOption,
                    const std::optional<double> &timeOption, const std::string &out,
                    const std::optional<std::string> &svg)
    {
        const planners::HexapodPlanningProblem problem = planners::loadHexapodPlanningProblem(file);
        if (!plannerOption)
            checkFilePlanner(file, problem);
        const std::string plannerName = plannerOption.value_or(problem.planner);
        const double timeLimit = timeOption.value_or(problem.timeLimit);
        const bool ours = benchmarking::ownsItsAtlas(registeredPlannerName(plannerName));
        HexapodPlanRun run = prepareHexapodPlanner(problem, plannerName);
        planners::HexapodPlanningContext &context = run.context;
        const ompl::base::PlannerPtr planner = run.planner;
        showProgress(*planner);
        context.setup->setPlanner(planner);
        context.setup->setup();
        std::cerr << "plan: " << problem.file.name << " with " << plannerName << " (manifold dimension "
                  << context.constraint->getManifoldDimension() << " in R^" << context.constraint->getAmbientDimension()
                  << "), time limit " << timeLimit << " s\n";

        const InterruptWatcher watcher;
        const std::atomic<bool> &interrupt = watcher.flag();
        const ompl::base::PlannerTerminationCondition ptc = ompl::base::plannerOrTerminationCondition(
            planners::timeLimitCondition(timeLimit),
            ompl::base::PlannerTerminationCondition([&interrupt] { return interrupt.load(); }));
        const ompl::base::PlannerStatus status = planners::solveUntil(*context.setup, *context.constraint, ptc);
        const auto *atlasPlanner = dynamic_cast<const planners::AtlasPlanner *>(planner.get());

        nlohmann::json json;
        std::vector<Eigen::VectorXd> states;
        json["status"] = planStatus(status, *planner);
        const std::string failure = planFailure(status, *planner);
        if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
        {
            ompl::geometric::PathGeometric path = context.setup->getSolutionPath();
            if (!ours)
                path.interpolate();
            for (const ompl::base::State *s : path.getStates())
                states.emplace_back(*s->as<ompl::base::ConstrainedStateSpace::StateType>());
        }
        const bool interrupted = interrupt.load();  // also when an optimising planner had a path
        json["planner"] = plannerName;
        json["mechanism"] = problem.file.name;

        // Every state re-checked independently of the constraint (Sect. 6.1): lengths, 500
        // wrenches of the ellipsoid's surface solved by J f = w, det J in F1.
        const std::vector<std::string> names = problem.coordinateNames();
        const planners::TransitionCost cost = planners::hexapodTransitionCost(problem);
        json["states"] = nlohmann::json::array();
        json["det_J"] = nlohmann::json::array();
        Eigen::VectorXd F(context.constraint->getCoDimension());
        double residual = 0.0, length = 0.0, costLength = 0.0, lengthMargin = 1e300, forceMargin = 1e300;
        double fMin = 1e300, fMax = -1e300, previous = 0.0;
        int feasible = 0, signChanges = 0;
        for (std::size_t k = 0; k < states.size(); ++k)
        {
            const Eigen::VectorXd &x = states[k];
            nlohmann::json state = nlohmann::json::object();
            for (int c = 0; c < 6; ++c)  // the angles in (−π, π]: the planner's are unwrapped
                state[names[c]] = jsonNumber(c < 3 ? x[c] : mechanisms::wrapAngle(x[c]));
            for (std::size_t j = 6; j < names.size(); ++j)
                state[names[j]] = jsonNumber(x[state_spaces::WrenchFeasibleConstraint::kOmega + static_cast<int>(j) - 6]);
            json["states"].push_back(state);
            const mechanisms::WrenchFeasibilityCheck check =
                mechanisms::checkWrenchFeasibility(problem.file.hexapod, x.head<6>(), 500);
            json["det_J"].push_back(jsonNumber(check.detJ));
            if (k > 0 && check.detJ * previous < 0.0)
                ++signChanges;
            previous = check.detJ;
            feasible += check.feasible() ? 1 : 0;
            lengthMargin = std::min(lengthMargin, check.minLengthMargin);
            forceMargin = std::min(forceMargin, check.minForceMargin);
            fMin = std::min(fMin, check.minForces.minCoeff());
            fMax = std::max(fMax, check.maxForces.maxCoeff());
            context.constraint->function(x, F);
            residual = std::max(residual, F.lpNorm<Eigen::Infinity>());
            if (k > 0)
            {
                length += (x - states[k - 1]).norm();
                costLength += cost(states[k - 1], x);
            }
        }
        const bool any = !states.empty();
        // No states (timeout, no_path): nothing was verified, so the counts are null, not 0.
        json["det_J_sign_changes"] = any ? nlohmann::json(signChanges) : nlohmann::json(nullptr);
        json["residual_max"] = any ? jsonNumber(residual) : nlohmann::json(nullptr);
        json["length"] = any ? jsonNumber(length) : nlohmann::json(nullptr);
        json["cost"] = any ? jsonNumber(costLength) : nlohmann::json(nullptr);
        json["verification"] = {{"wrenches_per_state", 500},
                                {"feasible_states", any ? nlohmann::json(feasible) : nlohmann::json(nullptr)},
                                {"min_length_margin", any ? jsonNumber(lengthMargin) : nlohmann::json(nullptr)},
                                {"min_force_margin", any ? jsonNumber(forceMargin) : nlohmann::json(nullptr)},
                                {"force_range", any ? nlohmann::json::array({jsonNumber(fMin), jsonNumber(fMax)})
                                                    : nlohmann::json(nullptr)}};
        json["charts"] = chartCount(*planner, *context.setup);
        json["time_s"] = context.setup->getLastPlanComputationTime();
        json["interrupted"] = interrupted;
        const std::string stoppedBy = stopCause(*planner, json["status"], interrupted);
        json["stopped_by"] = stoppedBy.empty() ? nlohmann::json(nullptr) : nlohmann::json(stoppedBy);
        json["failure"] = failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(failure);
        json["failed_expansions"] = failedExpansionsJson(atlasPlanner ? atlasPlanner->atlas() : nullptr, json["status"]);
        std::vector<std::pair<std::string, std::string>> outputs{{out, json.dump(2) + "\n"}};
        if (svg)
        {
            auto project = [&problem](const Eigen::VectorXd &x) {
                auto value = [&x](int c) { return x[c < 6 ? c : state_spaces::WrenchFeasibleConstraint::kOmega + c - 6]; };
                return Eigen::Vector2d(value(problem.plot[0]), value(problem.plot[1]));
            };
            PlanPlot picture;
            picture.title = problem.file.name + ": " + plannerName + ", " + json["status"].get<std::string>() + ", " +
                            std::to_string(json["charts"].get<std::size_t>()) + " charts";
            picture.xName = names[problem.plot[0]];
            picture.yName = names[problem.plot[1]];
            if (atlasPlanner && atlasPlanner->atlas())
                addAtlas(picture, *atlasPlanner->atlas(), project);
            for (const Eigen::VectorXd &x : states)
                picture.path.push_back(project(x));
            picture.start = project(context.start);
            picture.goal = project(context.goal);
            outputs.emplace_back(*svg, planPlotSvg(picture, plotPlane(picture)));
        }
        writeAllAtomically(outputs);
        std::cerr << planSummary(json["status"], failure, json["time_s"], json["charts"], stoppedBy);
        if (any)
            std::cerr << ", " << states.size() << " states, " << feasible << " verified wrench-feasible";
        std::cerr << "\n";
        return planExitCode(json["status"], interrupted);
    }
}
