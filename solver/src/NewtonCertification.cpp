#include "singularis/solver/NewtonCertification.h"

#include <cmath>

namespace singularis::solver
{
    bool certifyByNewton(const System &system, const Box &box, const NewtonOptions &options)
    {
        Eigen::VectorXd x(static_cast<Eigen::Index>(box.size()));
        for (std::size_t i = 0; i < box.size(); ++i)
            x[static_cast<Eigen::Index>(i)] = box[i].mid();
        if (!newtonSolve(system, x, options).converged)
            return false;
        // Inside up to the accuracy of the converged iterate (a side may be degenerate).
        for (std::size_t i = 0; i < box.size(); ++i)
        {
            const double xi = x[static_cast<Eigen::Index>(i)];
            const double tolerance = 1e-12 * (1.0 + std::abs(xi));
            if (!(box[i].lo - tolerance <= xi && xi <= box[i].hi + tolerance))
                return false;
        }
        return true;
    }
}
