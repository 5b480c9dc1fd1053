#include "singularis/solver/Newton.h"

#include <cmath>

#include <Eigen/QR>

namespace singularis::solver
{
    NewtonResult newtonSolve(const System &system, Eigen::VectorXd &x, const NewtonOptions &options)
    {
        NewtonResult result;
        Eigen::VectorXd f = system.evaluate(x);
        double norm = f.norm();
        Eigen::MatrixXd J;
        Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
        Eigen::VectorXd trial(x.size());
        Eigen::VectorXd ftrial(f.size());
        for (; result.iterations < options.maxIterations; ++result.iterations)
        {
            if (!std::isfinite(norm) || f.lpNorm<Eigen::Infinity>() <= options.tolerance)
                break;
            system.denseJacobian(x, J);
            cod.compute(J);
            Eigen::VectorXd step = cod.solve(-f);
            if (!step.allFinite())
                break;
            double excess = 0.0;
            for (Eigen::Index i = 0; i < step.size(); ++i)
                excess = std::max(excess, std::abs(step[i]) / (options.maxStepFraction * system.variable(static_cast<int>(i)).range.width()));
            if (excess > 1.0)
                step /= excess;
            bool improved = false;
            for (int halving = 0; halving < 8; ++halving)
            {
                trial = x + step;
                system.evaluate(trial, ftrial);
                const double n = ftrial.norm();
                if (std::isfinite(n) && n < norm)
                {
                    x = trial;
                    f = ftrial;
                    norm = n;
                    improved = true;
                    break;
                }
                step *= 0.5;
            }
            if (!improved)
                break;  // a least-squares point (or stagnation): no further progress
        }
        result.residual = f.size() ? f.lpNorm<Eigen::Infinity>() : 0.0;
        result.converged = std::isfinite(norm) && result.residual <= options.acceptance;
        return result;
    }
}
