#pragma once

#include <map>
#include <string>

#include <Eigen/Core>

#include "singularis/mechanisms/Formulation.h"
#include "singularis/solver/Newton.h"

namespace singularis::mechanisms
{
    /** A configuration q returned by a kinematic query. */
    struct Configuration
    {
        Eigen::VectorXd q;
        bool converged = false;
        double residual = 0.0;  ///< max |Φ_i| (and of the fixing equations) at q
    };

    /** Position analysis by Newton–Raphson (Sect. 2.1): a configuration on C where the `fixed`
        named coordinates take the given values (the inputs: forward kinematics; the outputs: inverse
        kinematics; nothing: any assembly), near the configuration described by `seed`.

        First directly: a least-squares Newton on Φ, the fixing equations and the seed's
        coordinates, which pulls the guess to the seed's branch, then minimum-norm Newton on Φ and
        the fixing equations alone. If that fails, by continuation: from the assembly nearest the
        seed, the fixed coordinates move to their targets in 4, 16 or 64 steps. Throws
        std::invalid_argument for unknown coordinate names. */
    Configuration solveConfiguration(const Formulation &formulation, const std::map<std::string, double> &fixed,
                                     const std::map<std::string, double> &seed,
                                     const solver::NewtonOptions &options = {});

    /** An assembled configuration: from the seed if it converges, otherwise from up to `attempts`
        random guesses drawn deterministically from `rngSeed`. With an empty seed, an assembly
        where L_y is singular (σ_min ≤ 1e-9, e.g. a dead centre reached from zero coordinates)
        is kept only if no random guess gives a nonsingular one. */
    Configuration findAssembly(const Formulation &formulation, const std::map<std::string, double> &seed,
                               int attempts = 200, unsigned rngSeed = 1);

    /** L, L_y, L_z at q with their determinants and smallest singular values (Sect. 2.1). */
    struct VelocityAnalysis
    {
        Eigen::MatrixXd L;
        Eigen::MatrixXd Ly;
        Eigen::MatrixXd Lz;
        bool hasLy = false;  ///< L_y is square (needs inputs)
        bool hasLz = false;  ///< L_z is square (needs outputs)
        double detLy = 0.0;
        double detLz = 0.0;
        double sigmaMinLy = 0.0;
        double sigmaMinLz = 0.0;
    };
    VelocityAnalysis analyseVelocity(const Formulation &formulation, const Eigen::Ref<const Eigen::VectorXd> &q);

    /** Mobility at a regular point: n = dim C = number of inputs = number of outputs (Sect. 2.1). */
    struct MobilityReport
    {
        int equations = 0;
        int variables = 0;
        int mobility = 0;        ///< n = variables − genericRank (or − equations when not assembled)
        bool assembled = false;  ///< a configuration on C was found
        Configuration configuration;
        int assemblyRank = 0;    ///< rank Φ_q at `configuration`
        int genericRank = 0;     ///< the highest rank Φ_q at `configuration` and at assemblies near it
                                 ///< (above assemblyRank when `configuration` is a singularity of C)
        int inputs = 0;
        int outputDimension = 0;
        int velocityRows = 0;
        int velocityCols = 0;
        int removedVelocityRows = 0;
        std::string problem;     ///< empty when the mechanism is non-redundant and consistent
    };

    /** Finds a regular assembled configuration, measures the mobility there and checks it against the
        inputs and outputs; trims dependent rows of L (Formulation::reduceVelocityRows). When Φ_q
        has dependent rows there, the rank is also taken at a few assemblies nearby, so that a seed
        at a singularity of C (where branches of C meet) gives the mobility of C around it. */
    MobilityReport analyseMobility(Formulation &formulation, const std::map<std::string, double> &seed);
}
