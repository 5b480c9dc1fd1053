#include "singularis/state_spaces/ConfigurationValidityChecker.h"

#include <ompl/base/spaces/constraint/ConstrainedStateSpace.h>

namespace singularis::state_spaces
{
    bool ConfigurationValidityChecker::isValid(const ompl::base::State *state) const
    {
        return isValid(*state->as<ompl::base::ConstrainedStateSpace::StateType>());
    }
}
