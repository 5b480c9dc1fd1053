#include "singularis/state_spaces/AllValidityChecker.h"

#include <algorithm>

namespace singularis::state_spaces
{
    AllValidityChecker::AllValidityChecker(const ompl::base::SpaceInformationPtr &si, std::vector<Part> parts)
      : ConfigurationValidityChecker(si), parts_(std::move(parts))
    {
    }

    bool AllValidityChecker::isValid(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        return std::all_of(parts_.begin(), parts_.end(), [&](const Part &p) { return p.second->isValid(x); });
    }
}
