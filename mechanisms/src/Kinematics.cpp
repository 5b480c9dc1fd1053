#include "singularis/mechanisms/Kinematics.h"

#include <cmath>
#include <random>
#include <sstream>

#include <Eigen/LU>
#include <Eigen/SVD>

namespace singularis::mechanisms
{
    namespace
    {
        solver::System withEquations(const solver::System &base, const std::vector<solver::Expression> &extra,
                                     const std::string &label)
        {
            solver::System system = base;
            for (const auto &e : extra)
                system.addEquation(e, label);
            return system;
        }

        int numericalRank(const Eigen::MatrixXd &A)
        {
            if (A.size() == 0)
                return 0;
            Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
            const auto &s = svd.singularValues();
            const double tol = 1e-8 * std::max(1.0, s[0]);
            int r = 0;
            for (int i = 0; i < s.size(); ++i)
                r += s[i] > tol ? 1 : 0;
            return r;
        }

        Eigen::MatrixXd columns(const Eigen::MatrixXd &L, const std::vector<int> &cols)
        {
            Eigen::MatrixXd M(L.rows(), cols.size());
            for (std::size_t i = 0; i < cols.size(); ++i)
                M.col(i) = L.col(cols[i]);
            return M;
        }
    }

    namespace
    {
        /** Newton from the guess built from the seed and the fixed values (phases 1 and 2). */
        Configuration solveDirect(const Formulation &formulation, const std::map<std::string, double> &fixed,
                                  const std::map<std::string, double> &seed, const solver::NewtonOptions &options)
        {
            std::map<std::string, double> guess = seed;
            for (const auto &[k, v] : fixed)
                guess[k] = v;
            const std::vector<solver::Expression> fixing = formulation.fixingEquations(fixed);
            Configuration result;
            result.q = formulation.initialGuess(guess);

            std::map<std::string, double> soft;
            for (const auto &[k, v] : seed)
                if (!fixed.count(k))
                    soft[k] = v;
            if (!soft.empty())
            {
                const solver::System pulled = withEquations(withEquations(formulation.system(), fixing, "fixed"),
                                                            formulation.fixingEquations(soft), "seed");
                solver::NewtonOptions relaxed = options;
                relaxed.maxIterations = 20;
                solver::newtonSolve(pulled, result.q, relaxed);
            }
            const solver::System target = withEquations(formulation.system(), fixing, "fixed");
            const solver::NewtonResult newton = solver::newtonSolve(target, result.q, options);
            // sin(θ − θ*) = 0 also holds at θ* + π: that root is not the configuration asked for.
            result.converged = newton.converged && formulation.onFixedBranch(fixed, result.q);
            result.residual = newton.residual;
            return result;
        }

        /** Continuation: from an assembly q0, move the fixed coordinates from their values at q0 to
            the targets in `steps` equal steps (angles along the shorter arc), Newton at each. */
        Configuration continueTo(const Formulation &formulation, const Configuration &start,
                                 const std::map<std::string, double> &fixed, int steps,
                                 const solver::NewtonOptions &options)
        {
            std::map<std::string, std::pair<double, double>> ends;
            for (const auto &[name, target] : fixed)
            {
                const int index = formulation.coordinateIndex(name);
                const double from = formulation.coordinateValue(index, start.q);
                const bool angle = formulation.coordinates()[index].type != NamedCoordinate::Type::Value;
                ends[name] = {from, angle ? from + std::remainder(target - from, 2.0 * M_PI) : target};
            }
            Configuration c = start;
            for (int k = 1; k <= steps; ++k)
            {
                const double t = static_cast<double>(k) / steps;
                std::map<std::string, double> values;
                for (const auto &[name, e] : ends)
                    values[name] = e.first + t * (e.second - e.first);
                const solver::System system = withEquations(formulation.system(), formulation.fixingEquations(values), "fixed");
                const solver::NewtonResult newton = solver::newtonSolve(system, c.q, options);
                c.converged = newton.converged && formulation.onFixedBranch(values, c.q);
                c.residual = newton.residual;
                if (!c.converged)
                    break;
            }
            return c;
        }
    }

    Configuration solveConfiguration(const Formulation &formulation, const std::map<std::string, double> &fixed,
                                     const std::map<std::string, double> &seed, const solver::NewtonOptions &options)
    {
        const Configuration direct = solveDirect(formulation, fixed, seed, options);
        if (direct.converged || fixed.empty())
            return direct;
        // Far from the seed's assembly the direct guess may not converge: follow the fixed values
        // from the assembly nearest the seed instead, with finer steps until Newton succeeds.
        const Configuration start = solveDirect(formulation, {}, seed, options);
        if (!start.converged)
            return direct;
        for (const int steps : {4, 16, 64})
        {
            const Configuration c = continueTo(formulation, start, fixed, steps, options);
            if (c.converged)
                return c;
        }
        return direct;
    }

    Configuration findAssembly(const Formulation &formulation, const std::map<std::string, double> &seed,
                               int attempts, unsigned rngSeed)
    {
        // Without a seed Newton starts from zero coordinates, which for many linkages (a slider-crank,
        // a four-bar) is a dead centre: an assembly, but forward singular, from which no input can be
        // followed. The random starts then look for a nonsingular one, kept if none is found.
        const auto singular = [&](const Configuration &c) {
            const VelocityAnalysis v = analyseVelocity(formulation, c.q);
            return seed.empty() && v.hasLy && !(v.sigmaMinLy > 1e-9);
        };
        Configuration best = solveConfiguration(formulation, {}, seed);
        if (best.converged && !singular(best))
            return best;
        const Configuration singularAssembly = best;
        std::mt19937 rng(rngSeed);
        const auto generators = formulation.generatorCoordinates();
        for (int a = 0; a < attempts; ++a)
        {
            std::map<std::string, double> guess;
            for (const auto &[name, range] : generators)
                guess[name] = std::uniform_real_distribution<double>(range.lo, range.hi)(rng);
            Configuration c;
            c.q = formulation.initialGuess(guess);
            const solver::NewtonResult newton = solver::newtonSolve(formulation.system(), c.q);
            c.converged = newton.converged;
            c.residual = newton.residual;
            if (c.converged && !singular(c))
                return c;
            if (!best.converged && !(c.residual >= best.residual))
                best = c;
        }
        return singularAssembly.converged ? singularAssembly : best;
    }

    VelocityAnalysis analyseVelocity(const Formulation &formulation, const Eigen::Ref<const Eigen::VectorXd> &q)
    {
        VelocityAnalysis a;
        const VelocityEquation &v = formulation.velocity();
        a.L = v.evaluate(q);
        const std::vector<int> y = v.yColumns(), z = v.zColumns();
        a.hasLy = formulation.hasInputs() && static_cast<int>(y.size()) == a.L.rows();
        a.hasLz = formulation.hasOutputs() && static_cast<int>(z.size()) == a.L.rows();
        auto fill = [](const Eigen::MatrixXd &M, double &det, double &sigma) {
            det = M.size() ? M.determinant() : 1.0;
            sigma = M.size() ? Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues().minCoeff() : 1.0;
        };
        if (a.hasLy)
        {
            a.Ly = columns(a.L, y);
            fill(a.Ly, a.detLy, a.sigmaMinLy);
        }
        if (a.hasLz)
        {
            a.Lz = columns(a.L, z);
            fill(a.Lz, a.detLz, a.sigmaMinLz);
        }
        return a;
    }

    MobilityReport analyseMobility(Formulation &formulation, const std::map<std::string, double> &seed)
    {
        MobilityReport r;
        const solver::System &system = formulation.system();
        r.equations = static_cast<int>(system.numEquations());
        r.variables = static_cast<int>(system.numVariables());
        r.mobility = r.variables - r.equations;
        r.inputs = static_cast<int>(formulation.inputNames().size());
        r.outputDimension = formulation.outputDimension();
        r.configuration = findAssembly(formulation, seed);
        r.assembled = r.configuration.converged;
        std::ostringstream problem;
        if (r.assembled)
        {
            Eigen::MatrixXd J;
            system.denseJacobian(r.configuration.q, J);
            r.assemblyRank = r.genericRank = numericalRank(J);
            Eigen::VectorXd regular = r.configuration.q;
            if (r.assemblyRank < r.equations)
            {
                // Dependent equations, or an assembly where C is singular (a bifurcation such as a
                // parallelogram's flattened pose): the rank of Φ_q there is below its rank on C
                // around it. The rank is taken at nearby assemblies too, and the highest kept.
                std::mt19937 rng(7);
                const double step = 1e-4 * std::max(1.0, r.configuration.q.cwiseAbs().maxCoeff());
                for (int k = 0; k < 4; ++k)
                {
                    Eigen::VectorXd q = r.configuration.q;
                    for (Eigen::Index i = 0; i < q.size(); ++i)
                        q[i] += std::uniform_real_distribution<double>(-step, step)(rng);
                    if (!solver::newtonSolve(system, q).converged)
                        continue;
                    system.denseJacobian(q, J);
                    if (const int rank = numericalRank(J); rank > r.genericRank)
                    {
                        r.genericRank = rank;
                        regular = q;
                    }
                }
            }
            r.mobility = r.variables - r.genericRank;
            r.removedVelocityRows = formulation.reduceVelocityRows(regular);
        }
        r.velocityRows = formulation.velocity().rows;
        r.velocityCols = formulation.velocity().cols;
        const bool plain = !formulation.hasInputs() && !formulation.hasOutputs();
        if (r.mobility <= 0 && !plain)
            problem << "the mechanism has mobility " << r.mobility << ": it cannot move";
        else if (formulation.hasInputs() && r.inputs != r.mobility)
            problem << "mobility " << r.mobility << " but " << r.inputs << " actuated coordinate(s): "
                    << (r.inputs < r.mobility ? "under-actuated" : "redundantly actuated (redundant mechanisms are out of scope)")
                    << "; Singularis needs as many inputs as degrees of freedom";
        else if (formulation.hasOutputs() && r.outputDimension != r.mobility)
            problem << "mobility " << r.mobility << " but the output has " << r.outputDimension
                    << " velocity component(s): the number of outputs must equal the mobility"
                    << (r.outputDimension > r.mobility ? "" : " (redundant mechanisms are out of scope)");
        else if (!plain && r.velocityRows + r.mobility != r.velocityCols)
            problem << "the velocity equation is " << r.velocityRows << " x " << r.velocityCols
                    << ", expected N x (N + n) with n = " << r.mobility;
        r.problem = problem.str();
        return r;
    }
}
