#pragma once

#include <memory>
#include <vector>

#include "singularis/mechanisms/MechanismFile.h"
#include "singularis/solver/Expression.h"
#include "singularis/state_spaces/AllValidityChecker.h"
#include "singularis/state_spaces/CSpaceConstraint.h"

namespace singularis::apps
{
    /** A mechanism file's `validity:` checkers on its C-space, as `singularis validity` uses them. */
    struct FileValidity
    {
        /** C, with the forward singularities as its det sign when the file has inputs, else the
            inverse ones. */
        std::shared_ptr<state_spaces::CSpaceConstraint> constraint;
        std::shared_ptr<state_spaces::AllValidityChecker> checker;  ///< `domain` first, then each entry
    };

    /** Builds the checkers of `file` (on the slice of `fixedEquations`, a planning problem's
        `fixed`); throws mechanisms::InputError at an entry with an unknown name or bad options. */
    FileValidity makeFileValidity(const mechanisms::MechanismFile &file,
                                  const std::vector<solver::Expression> &fixedEquations);
}
