#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "singularis/state_spaces/ConfigurationValidityChecker.h"

namespace singularis::state_spaces
{
    /** A composite: a state is valid iff every named checker finds it valid (checked in order,
        stopping at the first failure, so cheap checkers go first). */
    class AllValidityChecker final : public ConfigurationValidityChecker
    {
    public:
        using Part = std::pair<std::string, std::shared_ptr<const ConfigurationValidityChecker>>;

        AllValidityChecker(const ompl::base::SpaceInformationPtr &si, std::vector<Part> parts);

        using ConfigurationValidityChecker::isValid;
        bool isValid(const Eigen::Ref<const Eigen::VectorXd> &x) const override;

        const std::vector<Part> &parts() const
        {
            return parts_;
        }

    private:
        std::vector<Part> parts_;
    };
}
