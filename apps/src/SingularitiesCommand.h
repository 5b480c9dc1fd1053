#pragma once

#include <nlohmann/json.hpp>

#include "singularis/mechanisms/SingularitySystem.h"
#include "singularis/solver/BoxSet.h"
#include "singularis/solver/BranchAndPrune.h"

namespace singularis::apps
{
    /** boxes.json of `singularis singularities`: the set, the system's variables, every solution box
        (lo, hi, certified), the solver's stats (complete is false when a limit or an interrupt
        stopped it), its parameters and a description of the system. */
    nlohmann::json boxesJson(const mechanisms::SingularitySystem &s, const solver::BoxSet &set,
                             const solver::BranchAndPruneOptions &options, bool interrupted);
}
