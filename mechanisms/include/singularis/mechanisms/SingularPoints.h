#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "singularis/mechanisms/BoxClustering.h"
#include "singularis/mechanisms/Formulation.h"
#include "singularis/mechanisms/SingularitySystem.h"
#include "singularis/solver/BoxSet.h"
#include "singularis/solver/Newton.h"

namespace singularis::mechanisms
{
    /** A configuration refined from a solution box of a singularity system. */
    struct SingularPoint
    {
        Eigen::VectorXd q;            ///< Φ's variables
        Eigen::VectorXd x;            ///< the point of the singularity system (q, λ, ...)
        bool converged = false;       ///< both Newton runs reached their acceptance
        double residual = 0.0;        ///< max |f_i| of Φ (and the extra equations) at q
        double systemResidual = 0.0;  ///< max |f_i| of the singularity system at x
        int cluster = -1;             ///< index into SingularPoints::clusters
        int box = -1;                 ///< the box Newton started from
        bool representative = false;  ///< the cluster's point (else one more sample of an extended cluster)
        std::optional<double> sigmaMinLy;  ///< none without a square L_y
        std::optional<double> sigmaMinLz;  ///< none without a square L_z
        std::optional<double> detLy;
        std::optional<double> detLz;
        std::vector<SingularitySet> types;  ///< classifyConfiguration(q)
    };

    struct SingularPointsOptions
    {
        std::size_t maxPoints = 200;  ///< cap on the number of points (representatives first)
        /** A cluster whose hull is wider than isolatedSpan times its widest box side (over the
            configuration variables) approximates a set of dimension > 0, not an isolated point:
            besides its representative, one point per box is refined (up to maxPoints). The boxes
            that Algorithm 3.1 leaves around an isolated solution touch it, so their hull is at
            most about twice the widest of them. */
        double isolatedSpan = 4.0;
        double clusterTolerance = 1e-9;          ///< see clusterBoxes()
        double classificationTolerance = 1e-7;   ///< see classifyConfiguration()
        /** Newton on the singularity system; a tight tolerance, because at degenerate points
            (bifurcations, where Newton converges linearly) a residual r leaves q about √r away. */
        solver::NewtonOptions newton{1e-15, 1e-9, 100, 0.25};
    };

    struct SingularPoints
    {
        std::vector<BoxCluster> clusters;  ///< over the configuration variables
        std::vector<SingularPoint> points;
    };

    /** Points of a singularity set from its box approximation (Sect. 3.3): the boxes are grouped
        into connected components over the configuration variables (clusterBoxes()); from the
        centre of each cluster's most central box, minimum-norm Newton on the singularity system
        (which lands on the set, with its λ) and then on Φ alone (which puts q on C) gives the
        cluster's point. Extended clusters (sets of dimension > 0) also get one point per box. Each point is classified with
        classifyConfiguration(). Throws std::invalid_argument if the boxes do not have the
        system's variables. */
    SingularPoints singularPoints(const Formulation &formulation, const SingularitySystem &system,
                                  const solver::BoxSet &boxes, const SingularPointsOptions &options = {});
}
