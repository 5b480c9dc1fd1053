#include "singularis/benchmarking/PathVerification.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "singularis/state_spaces/VelocityDeterminant.h"

namespace singularis::benchmarking
{
    PathCheck verifyPath(const planners::PlanningProblem &problem, const planners::PlanningContext &context,
                         const std::vector<Eigen::VectorXd> &states, double goalTolerance)
    {
        constexpr double residualTolerance = 1e-6;
        const mechanisms::Formulation &f = *problem.file.formulation;
        const state_spaces::MechanismConstraint &c = *context.constraint;
        const int nq = c.configurationDimension();
        const mechanisms::VelocityEquation &L = f.velocity();
        std::optional<state_spaces::VelocityDeterminant> detLy;
        if (f.hasInputs() && static_cast<int>(L.yColumns().size()) == L.rows)
            detLy.emplace(L, L.yColumns(), nq);

        PathCheck check;
        check.minAbsDetLy = detLy ? INFINITY : std::nan("");
        if (states.empty())
            return check;
        bool ok = (states.front() - context.start).norm() <= 1e-6 && (states.back() - context.goal).norm() <= goalTolerance;
        for (std::size_t k = 0; k < states.size(); ++k)
        {
            const Eigen::VectorXd &x = states[k];
            ok = ok && context.isValid(x);  // the file's checkers: collisions, box sets, the domain
            const Eigen::VectorXd q = c.configuration(x);
            const double residual = c.residual(x);
            check.residualMax = std::max(check.residualMax, std::isfinite(residual) ? residual : INFINITY);
            ok = ok && residual <= residualTolerance;
            for (int v = 0; v < nq; ++v)
            {
                const solver::Interval &range = f.system().variable(v).range;
                ok = ok && q[v] >= range.lo - residualTolerance && q[v] <= range.hi + residualTolerance;
            }
            if (detLy)
                check.minAbsDetLy = std::min(check.minAbsDetLy, std::abs(detLy->value(q)));
            if (problem.avoid)
            {
                const double det = c.determinant(q);
                ok = ok && std::abs(det) >= 1.0 / problem.bMax && det * context.branch > 0.0;
            }
            if (k > 0)
                check.maxStep = std::max(check.maxStep, (x - states[k - 1]).norm());
        }
        check.verified = ok && check.maxStep <= 2.0 * problem.delta;
        return check;
    }
}
