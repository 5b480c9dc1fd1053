#pragma once

#include <string>

#include "singularis/solver/BoxSet.h"

namespace singularis::state_spaces
{
    /** A saved box set: boxes.json as written by `singularis singularities` (docs/cli.md). */
    struct BoxSetFile
    {
        std::string set;                 ///< "forward", "cspace", ...
        solver::BoxSet boxes;            ///< variables and boxes; of the stats only `complete` is read
        int configurationVariables = 0;  ///< system.configuration_variables: Φ's variables first
    };

    /** Reads boxes.json; throws std::runtime_error saying what is missing or malformed. */
    BoxSetFile readBoxSetFile(const std::string &path);
}
