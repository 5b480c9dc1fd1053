#include "singularis/state_spaces/DomainValidityChecker.h"

namespace singularis::state_spaces
{
    DomainValidityChecker::DomainValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                 std::shared_ptr<const MechanismConstraint> constraint, int branch)
      : ConfigurationValidityChecker(si), constraint_(std::move(constraint)), branch_(branch)
    {
    }

    bool DomainValidityChecker::isValid(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        if (!constraint_->inDomain(x))
            return false;
        if (branch_ == 0)
            return true;
        const double det = constraint_->determinant(constraint_->configuration(x));
        return branch_ > 0 ? det > 0.0 : det < 0.0;
    }
}
