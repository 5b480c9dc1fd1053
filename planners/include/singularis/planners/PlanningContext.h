#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>

#include "singularis/planners/PlannerSettings.h"
#include "singularis/planners/PlanningProblem.h"
#include "singularis/state_spaces/MechanismConstraint.h"

namespace singularis::planners
{
    /** OMPL's constrained state spaces (platform notes §2); by name, the `atlas`, `projected` and
        `tangent_bundle` kinds of the plugin registry. */
    enum class ConstrainedSpaceType
    {
        Projected,
        Atlas,
        TangentBundle
    };

    /** The constrained space of `type` over the constraint's ambient space, with OMPL's delta and
        (on atlas spaces) rho = r, epsilon and alpha of `settings`, its space information, and a
        SimpleSetup with `start` and `goal` (anchored as charts on atlas spaces). The caller sets
        the validity checker. */
    std::shared_ptr<ompl::geometric::SimpleSetup> makeConstrainedSetup(
        const std::shared_ptr<ompl::base::StateSpace> &ambient, const std::shared_ptr<ompl::base::Constraint> &constraint,
        ConstrainedSpaceType type, const PlannerSettings &settings, double delta, const Eigen::VectorXd &start,
        const Eigen::VectorXd &goal);

    /** The OMPL objects of a planning problem. */
    struct PlanningContext
    {
        /** SingularityFreeConstraint (avoidance) or CSpaceConstraint (`avoid: none`). */
        std::shared_ptr<state_spaces::MechanismConstraint> constraint;
        std::shared_ptr<ompl::geometric::SimpleSetup> setup;
        Eigen::VectorXd start;  ///< x_s in the ambient space
        Eigen::VectorXd goal;
        int branch = 0;         ///< sign of the watched determinant at the start (0 without avoidance)

        /** The space information's validity checker (the file's checkers: collisions, box sets; and
            D) at the ambient point x. */
        bool isValid(const Eigen::Ref<const Eigen::VectorXd> &x) const;
    };

    /** Builds the constraint with the problem's `fixed` equations, the ambient space over D, the
        constrained space of `type` (r, epsilon, alpha, delta become OMPL's rho, epsilon, alpha,
        delta on the atlas spaces), its space information, the DomainValidityChecker on the start's
        branch, and the start and goal (projected onto M; anchored on atlas spaces). */
    PlanningContext makePlanningContext(const PlanningProblem &problem, ConstrainedSpaceType type);

    /** Sets the problem's parameters on a planner: r, epsilon, alpha, delta, max_charts,
        full_atlas and the collision_penalty cost (clearancePenaltyCost, with the Euclidean
        heuristic) on the atlas planners, `range` = rho_s on OMPL planners over an atlas space
        (as OMPL's demos do), then every `parameters:` entry by name. Throws
        mechanisms::InputError at the entry when the planner has no such parameter or rejects
        its value. */
    void configurePlanner(ompl::base::Planner &planner, const PlanningProblem &problem, const PlanningContext &context);

    /** Sets parameters on a planner by the names it declares. Throws mechanisms::InputError at
        the parameter's line in `file` when the planner has no such parameter or rejects the value. */
    void setPlannerParameters(ompl::base::Planner &planner, const std::vector<PlannerParameter> &parameters,
                              const std::string &file);

    /** setup.solve(ptc) with the constraint's projections stopped once ptc holds, so that an OMPL
        planner's geodesic walk ends with the time limit or an interrupt (see MinimumNormConstraint);
        projections work again afterwards (to interpolate the path). */
    ompl::base::PlannerStatus solveUntil(ompl::geometric::SimpleSetup &setup, state_spaces::MinimumNormConstraint &constraint,
                                         const ompl::base::PlannerTerminationCondition &ptc);
}
