#pragma once

#include <memory>

#include <ompl/base/ConstrainedSpaceInformation.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include "../mechanisms/TestModels.h"
#include "singularis/mechanisms/Kinematics.h"
#include "singularis/state_spaces/CSpaceConstraint.h"
#include "singularis/state_spaces/DomainValidityChecker.h"
#include "singularis/state_spaces/MechanismConstraint.h"

namespace singularis::test
{
    /** Central differences of F, the independent reference for an analytic Jacobian. */
    inline Eigen::MatrixXd numericalJacobian(const ompl::base::Constraint &c, const Eigen::VectorXd &x)
    {
        const int n = static_cast<int>(c.getAmbientDimension()), k = static_cast<int>(c.getCoDimension());
        Eigen::MatrixXd J(k, n);
        Eigen::VectorXd fp(k), fm(k);
        for (int i = 0; i < n; ++i)
        {
            const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
            Eigen::VectorXd xp = x, xm = x;
            xp[i] += h;
            xm[i] -= h;
            c.function(xp, fp);
            c.function(xm, fm);
            J.col(i) = (fp - fm) / (2.0 * h);
        }
        return J;
    }

    /** A configuration completed by Newton from the file seed; fails the test if it does not converge. */
    inline Eigen::VectorXd configuration(const mechanisms::MechanismFile &file, const std::map<std::string, double> &fixed,
                                         const std::map<std::string, double> &seed = {})
    {
        const mechanisms::Configuration c =
            mechanisms::solveConfiguration(*file.formulation, fixed, seed.empty() ? file.seed : seed);
        EXPECT_TRUE(c.converged) << "residual " << c.residual;
        return c.q;
    }

    /** A SimpleSetup on `Space` over a mechanism constraint, with the domain validity checker on the
        given branch (sign of the watched determinant; 0: any). */
    template <typename Space = ompl::base::ProjectedStateSpace, typename Info = ompl::base::ConstrainedSpaceInformation>
    std::shared_ptr<ompl::geometric::SimpleSetup> constrainedSetup(
        const std::shared_ptr<state_spaces::MechanismConstraint> &constraint, const Eigen::VectorXd &start,
        const Eigen::VectorXd &goal, int branch)
    {
        auto space = std::make_shared<Space>(constraint->createAmbientSpace(), constraint);
        auto si = std::make_shared<Info>(space);
        space->setup();
        auto ss = std::make_shared<ompl::geometric::SimpleSetup>(si);
        ss->setStateValidityChecker(std::make_shared<state_spaces::DomainValidityChecker>(si, constraint, branch));
        ompl::base::ScopedState<> s(space), g(space);
        s->as<ompl::base::ConstrainedStateSpace::StateType>()->copy(start);
        g->as<ompl::base::ConstrainedStateSpace::StateType>()->copy(goal);
        ss->setStartAndGoalStates(s, g);
        return ss;
    }

    inline std::vector<Eigen::VectorXd> pathStates(const ompl::geometric::PathGeometric &path)
    {
        std::vector<Eigen::VectorXd> states;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            states.emplace_back(*path.getState(i)->as<ompl::base::ConstrainedStateSpace::StateType>());
        return states;
    }

    /** What an independent re-check of a path found. */
    struct PathCheck
    {
        double maxResidual = 0.0;     ///< max |F| at the states
        double minAbsDet = 1e300;     ///< min |det| at the states
        int offBranch = 0;            ///< states whose det has not the start's sign
        int denseOffBranch = 0;       ///< interpolated points, projected onto C, with the other sign
        int signChanges = 0;          ///< sign changes of det along the states
        double maxStep = 0.0;         ///< largest distance between consecutive states
    };

    /** Re-checks a path against `constraint` (all its equations, det computed from the
        configuration q of each state), and interpolates `dense` points between the
        configurations of consecutive states, each projected onto C by Newton on Φ and the extra
        equations (an independent CSpaceConstraint over q itself), checking the sign of det there
        too. */
    inline PathCheck checkPath(const state_spaces::MechanismConstraint &constraint,
                               const std::vector<solver::Expression> &extra, const std::vector<Eigen::VectorXd> &states,
                               int dense = 10)
    {
        PathCheck r;
        const state_spaces::CSpaceConstraint cspace(constraint.formulationPtr(), extra, constraint.watched(), false);
        const double sign = constraint.determinant(constraint.configuration(states.front())) > 0 ? 1.0 : -1.0;
        double previous = sign;
        for (std::size_t k = 0; k < states.size(); ++k)
        {
            const Eigen::VectorXd &x = states[k];
            r.maxResidual = std::max(r.maxResidual, constraint.residual(x));
            const double det = constraint.determinant(constraint.configuration(x));
            r.minAbsDet = std::min(r.minAbsDet, std::abs(det));
            r.offBranch += det * sign > 0 ? 0 : 1;
            r.signChanges += det * previous < 0 ? 1 : 0;
            previous = det;
            if (k == 0)
                continue;
            r.maxStep = std::max(r.maxStep, (x - states[k - 1]).norm());
            for (int i = 1; i < dense; ++i)
            {
                const double t = static_cast<double>(i) / dense;
                Eigen::VectorXd q = constraint.configuration((1 - t) * states[k - 1] + t * x);
                if (!cspace.project(q) || cspace.determinant(q) * sign <= 0)
                    ++r.denseOffBranch;
            }
        }
        return r;
    }
}
