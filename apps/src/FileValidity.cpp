#include "FileValidity.h"

#include <ompl/base/SpaceInformation.h>

#include "singularis/plugins/ValidityCheckers.h"
#include "singularis/state_spaces/DomainValidityChecker.h"

namespace singularis::apps
{
    FileValidity makeFileValidity(const mechanisms::MechanismFile &file,
                                  const std::vector<solver::Expression> &fixedEquations)
    {
        FileValidity v;
        const auto &f = file.formulation;
        v.constraint = std::make_shared<state_spaces::CSpaceConstraint>(
            f, std::vector<solver::Expression>{}, f->hasInputs() ? state_spaces::Avoid::Forward : state_spaces::Avoid::Inverse);
        const auto si = std::make_shared<ompl::base::SpaceInformation>(v.constraint->createAmbientSpace());
        v.checker = plugins::makeValidityChecker(plugins::builtinPlugins(), file, v.constraint, fixedEquations, si,
                                                 std::make_shared<state_spaces::DomainValidityChecker>(si, v.constraint));
        return v;
    }
}
