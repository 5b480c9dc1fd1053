#pragma once

#include <memory>

#include "singularis/planners/AtlasPlanner.h"
#include "singularis/state_spaces/CollisionModel.h"
#include "singularis/state_spaces/ConfigurationValidityChecker.h"

namespace singularis::planners
{
    /** A penalty on transitions that end close to a collision, for the atlas planners' cost (the
        book's ch. 7 proposes obstacle clearance as a term of the cost). */
    struct ClearancePenalty
    {
        double weight = 0.0;     ///< w
        double clearance = 0.0;  ///< d_0: no penalty at a distance of d_0 or more
    };

    /** C_ST(x_j, x_k) = ‖x_k − x_j‖ · (1 + w · max(0, 1 − d(q_k)/d_0)²): the Euclidean cost (5.15)
        raised near obstacles, d the smallest signed distance between checked bodies at
        the configuration q_k of x_k (CollisionModel::minDistance). Never below (5.15), so the Euclidean
        heuristic (5.16) stays optimistic. Not thread-safe: the model moves its objects. */
    TransitionCost clearancePenaltyCost(std::shared_ptr<const state_spaces::CollisionModel> model,
                                        state_spaces::ConfigurationMap configuration, const ClearancePenalty &penalty);
}
