#pragma once

#include <memory>

#include "singularis/state_spaces/ConfigurationValidityChecker.h"
#include "singularis/state_spaces/MechanismConstraint.h"

namespace singularis::state_spaces
{
    /** State validity on a constrained state space over a MechanismConstraint: the state lies in
        the domain D (variable ranges, |b| ≤ b_max), and, when a branch is set, the watched
        determinant has the branch's sign. OMPL's constrained spaces do not enforce the ambient
        bounds themselves, so this is what keeps an OMPL planner inside D; the sign test is an
        independent check (det computed from q, not from b) that a path never crosses the
        singularity locus between δ-steps. */
    class DomainValidityChecker final : public ConfigurationValidityChecker
    {
    public:
        DomainValidityChecker(const ompl::base::SpaceInformationPtr &si,
                              std::shared_ptr<const MechanismConstraint> constraint, int branch = 0);

        using ConfigurationValidityChecker::isValid;
        bool isValid(const Eigen::Ref<const Eigen::VectorXd> &x) const override;

        /** +1 or −1: the required sign of the watched determinant; 0: any. */
        void setBranch(int branch)
        {
            branch_ = branch;
        }
        int branch() const
        {
            return branch_;
        }

    private:
        std::shared_ptr<const MechanismConstraint> constraint_;
        int branch_;
    };
}
