#include "singularis/state_spaces/FclValidityChecker.h"

#include <ompl/base/spaces/constraint/ConstrainedStateSpace.h>

namespace singularis::state_spaces
{
    FclValidityChecker::FclValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                           std::shared_ptr<const CollisionModel> model, ConfigurationMap configuration)
      : ConfigurationValidityChecker(si), model_(std::move(model)), configuration_(std::move(configuration))
    {
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    bool FclValidityChecker::isValid(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        return !model_->inCollision(configuration_(x));
    }

    double FclValidityChecker::clearance(const ompl::base::State *state) const
    {
        const auto &x = *state->as<ompl::base::ConstrainedStateSpace::StateType>();
        return model_->minDistance(configuration_(x));
    }
}
