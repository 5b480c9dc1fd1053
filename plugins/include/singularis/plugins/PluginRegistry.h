#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <yaml-cpp/yaml.h>

#include "singularis/mechanisms/MechanismFile.h"
#include "singularis/planners/PlanningContext.h"
#include "singularis/plugins/Registry.h"
#include "singularis/solver/BranchAndPrune.h"
#include "singularis/state_spaces/ConfigurationValidityChecker.h"
#include "singularis/state_spaces/MechanismConstraint.h"

namespace boost::dll
{
    class shared_library;
}

namespace singularis::plugins
{
    /** A solver of polynomial systems that encloses their solution sets in boxes. */
    using SolverFactory = std::function<solver::BoxSet(const solver::System &, const solver::BranchAndPruneOptions &)>;

    /** An OMPL planner on a given space information. */
    using PlannerFactory = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)>;

    /** A kind of constrained state space: the OMPL objects of a planning problem on it. */
    using SpaceFactory = std::function<planners::PlanningContext(const planners::PlanningProblem &)>;

    class PluginRegistry;

    /** What a validity checker is built from: one entry of a file's `validity:` list
        (docs/yaml-format.md), on the ambient space of a MechanismConstraint. */
    struct ValidityCheckerRequest
    {
        const mechanisms::MechanismFile *file = nullptr;
        std::shared_ptr<const state_spaces::MechanismConstraint> constraint;
        std::vector<solver::Expression> fixedEquations;  ///< a slice of C (`planning: fixed:`)
        ompl::base::SpaceInformationPtr si;
        YAML::Node entry;    ///< the list entry, where errors are reported
        YAML::Node options;  ///< its options map; a null node for a bare name
        const PluginRegistry *registry = nullptr;  ///< for the solvers of on-demand box sets
    };

    /** A validity checker; throws mechanisms::InputError for bad options. */
    using ValidityCheckerFactory =
        std::function<std::shared_ptr<state_spaces::ConfigurationValidityChecker>(const ValidityCheckerRequest &)>;

    /** All the named, loadable parts of Singularis, one registry per kind. There is no global
        instance: builtinPlugins() makes one with the parts compiled in, and loadPlugins() adds
        those of external shared libraries. */
    class PluginRegistry
    {
    public:
        PluginRegistry();
        ~PluginRegistry();
        PluginRegistry(PluginRegistry &&) noexcept;
        PluginRegistry &operator=(PluginRegistry &&) noexcept;

        Registry<SolverFactory> &solvers()
        {
            return solvers_;
        }
        const Registry<SolverFactory> &solvers() const
        {
            return solvers_;
        }

        Registry<PlannerFactory> &planners()
        {
            return planners_;
        }
        const Registry<PlannerFactory> &planners() const
        {
            return planners_;
        }

        Registry<SpaceFactory> &spaces()
        {
            return spaces_;
        }
        const Registry<SpaceFactory> &spaces() const
        {
            return spaces_;
        }
        Registry<ValidityCheckerFactory> &validityCheckers()
        {
            return validityCheckers_;
        }
        const Registry<ValidityCheckerFactory> &validityCheckers() const
        {
            return validityCheckers_;
        }

        /** Loads every shared library (`*.so`) of a directory and calls its registration
            function, exported with SINGULARIS_PLUGIN (Plugin.h). The libraries stay loaded as
            long as the registry lives, since the parts they created use their code. Throws
            std::runtime_error naming the library on failure. */
        void loadPlugins(const std::string &directory);

        /** loadPlugins() on each directory of a ':'-separated list (SINGULARIS_PLUGIN_PATH). */
        void loadPluginPath(const std::string &path);

    private:
        // Declared first so that they are unloaded last, after the factories they hold code of.
        std::vector<std::unique_ptr<boost::dll::shared_library>> libraries_;
        Registry<SolverFactory> solvers_{"solver"};
        Registry<PlannerFactory> planners_{"planner"};
        Registry<SpaceFactory> spaces_{"state space"};
        Registry<ValidityCheckerFactory> validityCheckers_{"validity checker"};
    };

    /** A registry holding the built-in plugins (the `branch_and_prune` solver, our atlas planners,
        OMPL's geometric planners by their OMPL names, the `atlas`, `projected` and `tangent_bundle`
        state spaces, the `fcl`, `singularity_boxes` and `workspace_boxes` validity checkers). */
    PluginRegistry builtinPlugins();
}
