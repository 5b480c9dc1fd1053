#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>

#include "singularis/mechanisms/HexapodFile.h"
#include "singularis/planners/AtlasPlanner.h"
#include "singularis/planners/PlannerSettings.h"
#include "singularis/planners/PlanningContext.h"
#include "singularis/planners/PlanningProblem.h"
#include "singularis/state_spaces/WrenchFeasibleConstraint.h"

namespace singularis::planners
{
    /** The transition cost of a hexapod problem (Sect. 6.4). */
    enum class HexapodCost
    {
        Euclidean,    ///< (5.15) in the ambient space
        So3Geodesic,  ///< the rotation-only slices of Robot 1
        SphereArc     ///< (6.20), the sphere task
    };

    /** A wrench-feasible path-planning query on a hexapod: the `planning:` section of a hexapod
        file (docs/planning.md §6), start and goal completed to poses. */
    struct HexapodPlanningProblem : PlannerSettings
    {
        mechanisms::HexapodFile file;
        state_spaces::PoseConstraints pose;        ///< `fixed` (6.14), `pose_parameters`, `pose_equations` (6.15)
        state_spaces::WrenchFeasibleDomain domain; ///< `domain`, `length_margin`, `force_margin`
        Eigen::VectorXd start;  ///< (x, y, z, φ, θ, σ, ω)
        Eigen::VectorXd goal;
        HexapodCost cost = HexapodCost::Euclidean;
        Eigen::Vector3d sphereCentre = Eigen::Vector3d::Zero();
        double sphereRadius = 0.0;
        /** `plot`: the two coordinates of `--svg`, indices into coordinateNames(); default the
            first two pose parameters, else the first two pose coordinates not in `fixed`. */
        std::vector<int> plot;

        /** The planner settings with the hexapods' defaults: r 10, ε 5, δ 5 (lengths in mm). */
        HexapodPlanningProblem();

        /** x, y, z, phi, theta, sigma, then the pose parameters. */
        std::vector<std::string> coordinateNames() const;
    };

    /** Reads a hexapod file with a `planning:` section. Throws mechanisms::InputError
        (file:line:column) for every bad value, and for a start or goal that the pose constraints do
        not determine, that is not wrench-feasible, or that lies outside the domain. */
    HexapodPlanningProblem loadHexapodPlanningProblem(const std::string &path);
    /** The same, for a hexapod file already read (its `planning:` section). */
    HexapodPlanningProblem loadHexapodPlanningProblem(mechanisms::HexapodFile file);

    /** The OMPL objects of a hexapod problem. */
    struct HexapodPlanningContext
    {
        std::shared_ptr<state_spaces::WrenchFeasibleConstraint> constraint;
        std::shared_ptr<ompl::geometric::SimpleSetup> setup;
        Eigen::VectorXd start;  ///< x_s on M
        Eigen::VectorXd goal;
    };

    /** The constraint, the ambient space over D, the constrained space of `type`, a validity
        checker keeping states in D, and the start and goal on M. */
    HexapodPlanningContext makeHexapodPlanningContext(const HexapodPlanningProblem &problem, ConstrainedSpaceType type);

    /** The problem's cost as a TransitionCost. */
    TransitionCost hexapodTransitionCost(const HexapodPlanningProblem &problem);

    /** r, epsilon, alpha, delta, max_charts, full_atlas and the cost on the atlas planners, then
        every `parameters:` entry by name (InputError for an unknown one). */
    void configureHexapodPlanner(ompl::base::Planner &planner, const HexapodPlanningProblem &problem);
}
