#include "singularis/state_spaces/ConfigurationValidityChecker.h"

#include <ompl/base/spaces/constraint/ConstrainedStateSpace.h>

#include "singularis/state_spaces/MechanismConstraint.h"

namespace singularis::state_spaces
{
    ConfigurationMap configurationMap(std::shared_ptr<const MechanismConstraint> constraint)
    {
        return [constraint = std::move(constraint)](const Eigen::Ref<const Eigen::VectorXd> &x) {
            return constraint->configuration(x);
        };
    }

    bool ConfigurationValidityChecker::isValid(const ompl::base::State *state) const
    {
        return isValid(*state->as<ompl::base::ConstrainedStateSpace::StateType>());
    }
}
