#include "singularis/planners/PlanningContext.h"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include <boost/algorithm/string/classification.hpp>
#include <boost/algorithm/string/split.hpp>

#include <ompl/base/ConstrainedSpaceInformation.h>
#include <ompl/base/spaces/constraint/AtlasStateSpace.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>
#include <ompl/base/spaces/constraint/TangentBundleStateSpace.h>

#include "singularis/mechanisms/Geometry.h"
#include "singularis/mechanisms/InputError.h"
#include "singularis/mechanisms/JointFormulation.h"
#include "singularis/planners/AtlasPlanner.h"
#include "singularis/state_spaces/CSpaceConstraint.h"
#include "singularis/state_spaces/DomainValidityChecker.h"
#include "singularis/state_spaces/SingularityFreeConstraint.h"

namespace singularis::planners
{
    std::shared_ptr<ompl::geometric::SimpleSetup> makeConstrainedSetup(
        const std::shared_ptr<ompl::base::StateSpace> &ambient, const std::shared_ptr<ompl::base::Constraint> &constraint,
        ConstrainedSpaceType type, const PlannerSettings &settings, double delta, const Eigen::VectorXd &start,
        const Eigen::VectorXd &goal)
    {
        namespace ob = ompl::base;
        std::shared_ptr<ob::ConstrainedStateSpace> space;
        ob::SpaceInformationPtr si;
        switch (type)
        {
            case ConstrainedSpaceType::Projected:
                space = std::make_shared<ob::ProjectedStateSpace>(ambient, constraint);
                si = std::make_shared<ob::ConstrainedSpaceInformation>(space);
                break;
            case ConstrainedSpaceType::Atlas:
                space = std::make_shared<ob::AtlasStateSpace>(ambient, constraint);
                si = std::make_shared<ob::ConstrainedSpaceInformation>(space);
                break;
            case ConstrainedSpaceType::TangentBundle:
                space = std::make_shared<ob::TangentBundleStateSpace>(ambient, constraint);
                si = std::make_shared<ob::TangentBundleSpaceInformation>(space);
                break;
        }
        space->setDelta(delta);
        auto *atlas = dynamic_cast<ob::AtlasStateSpace *>(space.get());
        if (atlas)
        {
            atlas->setRho(settings.radius);
            atlas->setEpsilon(settings.epsilon);
            atlas->setAlpha(settings.alpha);
        }
        space->setup();
        auto setup = std::make_shared<ompl::geometric::SimpleSetup>(si);
        ob::ScopedState<> s(space), g(space);
        s->as<ob::ConstrainedStateSpace::StateType>()->copy(start);
        g->as<ob::ConstrainedStateSpace::StateType>()->copy(goal);
        if (atlas)
        {
            atlas->anchorChart(s.get());
            atlas->anchorChart(g.get());
        }
        setup->setStartAndGoalStates(s, g);
        return setup;
    }

    PlanningContext makePlanningContext(const PlanningProblem &problem, ConstrainedSpaceType type)
    {
        PlanningContext c;
        if (problem.avoid)
            c.constraint = std::make_shared<state_spaces::SingularityFreeConstraint>(problem.file.formulation, problem.bMax,
                                                                                     *problem.avoid, fixedEquations(problem),
                                                                                     problem.simplifyEquations);
        else
            c.constraint = std::make_shared<state_spaces::CSpaceConstraint>(
                problem.file.formulation, fixedEquations(problem),
                problem.file.formulation->hasInputs() ? state_spaces::Avoid::Forward : state_spaces::Avoid::Inverse,
                problem.simplifyEquations);
        c.start = c.constraint->lift(problem.startConfiguration);
        c.goal = c.constraint->lift(problem.goalConfiguration);
        c.constraint->project(c.start);
        c.constraint->project(c.goal);
        if (problem.avoid)
            c.branch = c.constraint->determinant(c.constraint->configuration(c.start)) > 0.0 ? 1 : -1;

        c.setup = makeConstrainedSetup(c.constraint->createAmbientSpace(), c.constraint, type, problem, problem.delta,
                                       c.start, c.goal);
        c.setup->setStateValidityChecker(std::make_shared<state_spaces::DomainValidityChecker>(
            c.setup->getSpaceInformation(), c.constraint, c.branch));
        return c;
    }
    void configurePlanner(ompl::base::Planner &planner, const PlanningProblem &problem, const PlanningContext &context)
    {
        if (auto *atlas = dynamic_cast<AtlasPlanner *>(&planner))
        {
            atlas->setRadius(problem.radius);
            atlas->setEpsilon(problem.epsilon);
            atlas->setAlpha(problem.alpha);
            atlas->setDelta(problem.delta);
            atlas->setMaxCharts(problem.maxCharts);
            atlas->setFullAtlas(problem.fullAtlas);
            if (problem.clearancePenalty)
            {
                auto model = std::make_shared<const state_spaces::CollisionModel>(
                    std::dynamic_pointer_cast<const mechanisms::JointFormulation>(problem.file.formulation),
                    mechanisms::loadGeometry(problem.file));
                atlas->setTransitionCost(
                    clearancePenaltyCost(std::move(model), state_spaces::configurationMap(context.constraint),
                                         *problem.clearancePenalty));
                atlas->setHeuristic([](const Eigen::VectorXd &x, const Eigen::VectorXd &goal) { return (goal - x).norm(); });
            }
        }
        else if (const auto *space =
                     dynamic_cast<const ompl::base::AtlasStateSpace *>(context.setup->getStateSpace().get()))
        {
            if (planner.params().hasParam("range"))
                planner.params().setParam("range", std::to_string(space->getRho_s()));
        }
        setPlannerParameters(planner, problem.parameters, problem.file.path);
    }

    ompl::base::PlannerStatus solveUntil(ompl::geometric::SimpleSetup &setup, state_spaces::MinimumNormConstraint &constraint,
                                         const ompl::base::PlannerTerminationCondition &ptc)
    {
        struct Restart  // projections work again however solve() ends
        {
            state_spaces::MinimumNormConstraint &constraint;
            ~Restart()
            {
                constraint.setProjectionStop({});
            }
        } restart{constraint};
        constraint.setProjectionStop([&ptc] { return ptc(); });
        return setup.solve(ptc);
    }

    bool PlanningContext::isValid(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        const ompl::base::SpaceInformationPtr &si = setup->getSpaceInformation();
        ompl::base::State *state = si->allocState();
        state->as<ompl::base::ConstrainedStateSpace::StateType>()->copy(x);
        const bool valid = si->isValid(state);
        si->freeState(state);
        return valid;
    }

    void setPlannerParameters(ompl::base::Planner &planner, const std::vector<PlannerParameter> &parameters,
                              const std::string &file)
    {
        for (const PlannerParameter &p : parameters)
        {
            if (!planner.params().hasParam(p.name))
                throw mechanisms::InputError(file, p.nameLine, p.nameColumn,
                                             "planner " + planner.getName() + " has no parameter '" + p.name + "'");
            bool accepted = false;
            try
            {
                accepted = planner.params().setParam(p.name, p.value);
            }
            catch (const std::exception &)
            {
                accepted = false;  // a setter that validates its value (e.g. a negative radius)
            }
            if (!accepted)
                throw mechanisms::InputError(file, p.line, p.column,
                                             "planner " + planner.getName() + " rejects '" + p.value + "' for '" + p.name + "'");
            // OMPL's setters take what they are given, or truncate it (an integer parameter), and a
            // value below the parameter's range is replaced at setup (a negative range): both are
            // errors here, as is a fraction (range 0 to 1) above 1.
            const auto number = [](const std::string &text) -> std::optional<double> {
                char *end = nullptr;
                const double v = std::strtod(text.c_str(), &end);
                return !text.empty() && end == text.c_str() + text.size() ? std::optional<double>(v) : std::nullopt;
            };
            const std::optional<double> given = number(p.value);
            std::string stored;
            planner.params().getParam(p.name, stored);
            const std::optional<double> kept = number(stored);
            if (given && kept && std::abs(*given - *kept) > 1e-3 * std::max(1e-12, std::abs(*given)))  // not a rounding
                throw mechanisms::InputError(file, p.line, p.column, "planner " + planner.getName() + " would take " + stored +
                                                                         " for '" + p.name + "', not '" + p.value + "'");
            std::vector<std::string> bounds;
            const std::string suggestion = planner.params()[p.name].getRangeSuggestion();
            boost::algorithm::split(bounds, suggestion, boost::algorithm::is_any_of(":"));
            if (given && bounds.size() == 3)
            {
                const std::optional<double> lo = number(bounds[0]), hi = number(bounds[2]);
                if ((lo && *given < *lo) || (lo && hi && *lo == 0.0 && *hi == 1.0 && *given > 1.0))
                    throw mechanisms::InputError(file, p.line, p.column,
                                                 "planner " + planner.getName() + "'s '" + p.name + "' must lie in its range " +
                                                     bounds[0] + " to " + bounds[2] + ", not " + p.value);
            }
        }
    }
}
