#pragma once

#include <memory>

#include "singularis/solver/BoxSet.h"

namespace singularis::solver
{
    /** \brief Outcome of Contractor::contract. */
    enum class Contraction
    {
        Empty,       ///< the box provably holds no solution
        Contracted,  ///< some bound moved inwards
        Unchanged    ///< no bound moved
    };

    /** \brief Scratch memory of one contractor for one thread (as Pinocchio's Data is to its
        Model): created once by Contractor::createWorkspace and reused for every box, so that the
        inner loop of branch-and-prune does not allocate. */
    struct ContractorWorkspace
    {
        virtual ~ContractorWorkspace() = default;
    };

    /** \brief A box contractor, as in IBEX: replaces a box by a sub-box holding every solution of
        the original box, or proves that there is none.

        contract() is const and writes only to its workspace, so one contractor serves all
        threads, each with a workspace of its own; its result is a function of the box (and of
        a warm start explicitly set in the workspace, if the contractor has one), never of the
        boxes the workspace saw before. */
    class Contractor
    {
    public:
        virtual ~Contractor() = default;

        /** \brief Scratch memory for contract(), one per thread. */
        virtual std::unique_ptr<ContractorWorkspace> createWorkspace() const = 0;

        /** \brief Contracts \e box in place; \e workspace must come from createWorkspace() of this
            contractor. */
        virtual Contraction contract(Box &box, ContractorWorkspace &workspace) const = 0;
    };
}
