#pragma once

#include <memory>
#include <vector>

#include "singularis/planners/PlanningContext.h"
#include "singularis/plugins/PluginRegistry.h"
#include "singularis/state_spaces/AllValidityChecker.h"

namespace singularis::plugins
{
    /** The built-in validity checkers: `fcl` (collisions of the file's geometry, FCL),
        `singularity_boxes` (invalid inside a singularity set's boxes) and `workspace_boxes`
        (invalid outside a set's boxes), the box sets read from a boxes.json or computed on demand
        by the `branch_and_prune` solver. */
    void addBuiltinValidityCheckers(PluginRegistry &registry);

    /** The file's `validity:` list (docs/yaml-format.md) as one composite checker: `domain` first
        (named "domain"), then each entry, built by its registered factory. Throws
        mechanisms::InputError at an entry with an unknown name or bad options. */
    std::shared_ptr<state_spaces::AllValidityChecker>
    makeValidityChecker(const PluginRegistry &registry, const mechanisms::MechanismFile &file,
                        const std::shared_ptr<const state_spaces::MechanismConstraint> &constraint,
                        const std::vector<solver::Expression> &fixedEquations, const ompl::base::SpaceInformationPtr &si,
                        std::shared_ptr<const state_spaces::ConfigurationValidityChecker> domain);

    /** When the problem's file has a `validity:` list, replaces the context's domain checker by
        makeValidityChecker() over it (before the setup is set up). */
    void installValidityCheckers(planners::PlanningContext &context, const planners::PlanningProblem &problem,
                                 const PluginRegistry &registry);
}
