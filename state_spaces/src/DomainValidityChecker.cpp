#include "singularis/state_spaces/DomainValidityChecker.h"

#include <ompl/base/spaces/constraint/ConstrainedStateSpace.h>

namespace singularis::state_spaces
{
    DomainValidityChecker::DomainValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                 std::shared_ptr<const MechanismConstraint> constraint, int branch)
      : ompl::base::StateValidityChecker(si), constraint_(std::move(constraint)), branch_(branch)
    {
    }

    bool DomainValidityChecker::isValid(const ompl::base::State *state) const
    {
        const auto &x = *state->as<ompl::base::ConstrainedStateSpace::StateType>();
        if (!constraint_->inDomain(x))
            return false;
        if (branch_ == 0)
            return true;
        const double det = constraint_->determinant(x.head(constraint_->configurationDimension()));
        return branch_ > 0 ? det > 0.0 : det < 0.0;
    }
}
