#include "singularis/planners/ClearancePenalty.h"

#include <algorithm>

namespace singularis::planners
{
    TransitionCost clearancePenaltyCost(std::shared_ptr<const state_spaces::CollisionModel> model,
                                        state_spaces::ConfigurationMap configuration, const ClearancePenalty &penalty)
    {
        return [model = std::move(model), configuration = std::move(configuration), penalty](const Eigen::VectorXd &from,
                                                                                           const Eigen::VectorXd &to) {
            const double d = model->minDistance(configuration(to));
            const double shortfall = std::max(0.0, 1.0 - d / penalty.clearance);
            return (to - from).norm() * (1.0 + penalty.weight * shortfall * shortfall);
        };
    }
}
