#pragma once

#include <memory>
#include <string>
#include <vector>

#include "singularis/solver/BoxSet.h"
#include "singularis/state_spaces/ConfigurationValidityChecker.h"

namespace singularis::state_spaces
{
    /** Validity from a box approximation of a set over the configuration q of x (`configuration`,
        or q = x.head(n_q) without it):
        `Avoid` (a singularity set, Sect. 3.3) makes a state invalid inside any box inflated by a
        margin; `Require` (a workspace or C-space set) makes it invalid outside all of them.

        The boxes keep their first n_q intervals (Φ's variables come first in every singularity
        system, SingularitySystem.h). They are indexed by a Boost.Geometry R-tree on the (up to)
        four configuration variables along which the box centres spread most; a query intersects
        the point with the tree, then tests the candidates on all n_q variables. Queries are
        const and allocate only the candidate list. */
    class BoxSetValidityChecker final : public ConfigurationValidityChecker
    {
    public:
        enum class Mode
        {
            Avoid,
            Require
        };

        /** Throws std::invalid_argument when a box has fewer than n_q intervals or the margin is
            negative. */
        BoxSetValidityChecker(const ompl::base::SpaceInformationPtr &si, const solver::BoxSet &boxes,
                              int configurationDimension, double margin, Mode mode,
                              ConfigurationMap configuration = {});
        ~BoxSetValidityChecker() override;

        using ConfigurationValidityChecker::isValid;
        bool isValid(const Eigen::Ref<const Eigen::VectorXd> &x) const override;

        /** True when q lies in some inflated box. */
        bool contains(const Eigen::Ref<const Eigen::VectorXd> &q) const;

        std::size_t boxCount() const
        {
            return lo_.size();
        }

    private:
        struct Index;
        int dimension_;
        Mode mode_;
        ConfigurationMap configuration_;
        std::vector<Eigen::VectorXd> lo_, hi_;  ///< inflated boxes over q
        std::vector<int> indexed_;              ///< the configuration variables of the R-tree
        std::unique_ptr<Index> index_;
    };
}
