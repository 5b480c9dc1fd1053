#pragma once

#include <functional>
#include <memory>

#include <Eigen/Core>
#include <ompl/base/StateValidityChecker.h>

namespace singularis::state_spaces
{
    class MechanismConstraint;

    /** x ↦ q: the configuration of an ambient point (MechanismConstraint::configuration). */
    using ConfigurationMap = std::function<Eigen::VectorXd(const Eigen::Ref<const Eigen::VectorXd> &)>;

    /** The ConfigurationMap of `constraint`, which it keeps alive. */
    ConfigurationMap configurationMap(std::shared_ptr<const MechanismConstraint> constraint);

    /** A state validity checker on the ambient points x of a MechanismConstraint, so that
        the same check serves OMPL's constrained state spaces (isValid) and callers holding a bare
        configuration (the `validity` command, tests, composites). */
    class ConfigurationValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        using ompl::base::StateValidityChecker::StateValidityChecker;

        /** Reads the state of a ConstrainedStateSpace as x. */
        bool isValid(const ompl::base::State *state) const final;

        virtual bool isValid(const Eigen::Ref<const Eigen::VectorXd> &x) const = 0;
    };
}
