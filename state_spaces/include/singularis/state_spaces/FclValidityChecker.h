#pragma once

#include <memory>

#include "singularis/state_spaces/CollisionModel.h"
#include "singularis/state_spaces/ConfigurationValidityChecker.h"

namespace singularis::state_spaces
{
    /** Collision-free states (FCL): valid when no checked pair of bodies of the CollisionModel
        intersects at the configuration q of x; the clearance is the smallest signed distance. One model
        per checker: not thread-safe. */
    class FclValidityChecker final : public ConfigurationValidityChecker
    {
    public:
        FclValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const CollisionModel> model,
                           ConfigurationMap configuration);

        using ConfigurationValidityChecker::isValid;
        bool isValid(const Eigen::Ref<const Eigen::VectorXd> &x) const override;
        double clearance(const ompl::base::State *state) const override;

        const CollisionModel &model() const
        {
            return *model_;
        }

    private:
        std::shared_ptr<const CollisionModel> model_;
        ConfigurationMap configuration_;
    };
}
