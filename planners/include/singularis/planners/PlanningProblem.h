#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "singularis/mechanisms/MechanismFile.h"
#include "singularis/planners/ClearancePenalty.h"
#include "singularis/planners/PlannerSettings.h"
#include "singularis/state_spaces/MechanismConstraint.h"

namespace singularis::planners
{
    /** A start or goal coordinate given outside the problem file (a benchmark config's
        `start.NAME`), with where it was written. */
    struct CoordinateOverride
    {
        std::string name;
        double value = 0.0;
        std::string file;
        int line = 0;
        int column = 0;
    };

    /** Start and goal coordinates that replace or add to the file's `start` and `goal`. */
    struct QueryOverrides
    {
        std::vector<CoordinateOverride> start;
        std::vector<CoordinateOverride> goal;
    };

    /** A path-planning query on a mechanism: the `planning:` section of a mechanism file
        (docs/planning.md), with the start and goal configurations completed by Newton. */
    struct PlanningProblem : PlannerSettings
    {
        mechanisms::MechanismFile file;
        mechanisms::MobilityReport mobility;      ///< the file's mobility check (checkMobility)
        std::map<std::string, double> start;      ///< named coordinates fixed at the start
        std::map<std::string, double> goal;
        std::map<std::string, double> fixed;      ///< named coordinates held along the path
        std::optional<state_spaces::Avoid> avoid; ///< none: plan on C (no avoidance)
        double bMax = 0.0;                        ///< |b| ≤ b_max (Sect. 5.2)
        std::optional<ClearancePenalty> clearancePenalty;  ///< `collision_penalty`: atlas planners' cost
        std::vector<std::string> plot;            ///< two named coordinates for the SVG
        bool simplifyEquations = true;            ///< `simplify_equations`: ambient coordinates after AffineElimination
        Eigen::VectorXd startConfiguration;       ///< q_s on C, satisfying `fixed`
        Eigen::VectorXd goalConfiguration;
    };

    /** Reads a mechanism file with a `planning:` section, checks its mobility and completes the
        start and goal: the given coordinates and `fixed` are held, the rest found by Newton
        (mechanisms::solveConfiguration) from `start_seed` / `goal_seed` or the file's seed.
        Throws mechanisms::InputError (file:line:column) for every bad value, unknown keys, a
        start or goal that does not converge, or a start outside |b| ≤ b_max, or a `collision_penalty` without geometry. `overrides` replace
        or add start and goal coordinates before the completion; an unknown name is an InputError
        where the override was written. */
    PlanningProblem loadPlanningProblem(const std::string &path, const QueryOverrides &overrides = {});

    /** The extra equations of `fixed` (Formulation::fixingEquations). */
    std::vector<solver::Expression> fixedEquations(const PlanningProblem &problem);
}
