#pragma once

#include <string>
#include <vector>

#include "singularis/mechanisms/Formulation.h"
#include "singularis/mechanisms/SingularitySet.h"
#include "singularis/solver/Expression.h"
#include "singularis/solver/System.h"

namespace singularis::mechanisms
{
    struct SingularitySystemOptions
    {
        /** ε of the nonzero conditions (3.21) m_vᵀm_v ≥ ε (RI, II) and (3.22) m_uᵀm_u ≥ ε (RO, IO):
            solutions whose m_v (m_u) has a squared norm below ε are lost. */
        double epsilon = 1e-4;
        /** Equations in q added to Φ, e.g. Formulation::fixingEquations() for a slice of the set. */
        std::vector<solver::Expression> extraEquations;
        /** For Forward and Inverse, use L_yᵀλ = 0 (L_zᵀλ = 0) instead of L_y λ = 0 when it has
            fewer λ components to search: after the components forced to zero are dropped and less
            one per row of two constant entries, which branch and prune eliminates (same q-set,
            Sect. 2.1). */
        bool allowTransposed = true;
        /** Inequalities g(q) ≥ 0 added with extraEquations, e.g. Formulation::fixingBranches(). */
        std::vector<solver::Expression> extraInequalities;
    };

    /** A singularity set as the solution set of a polynomial system (Sect. 2.1, 2.3, 3.3).

        Variables: Φ's variables first, with the same indices and names, then the unit vector λ
        ("lambda1", ...) and, for IO and II, the rate variables ("mu.<column>", "mv.<column>").
        Equations: Φ and the extra equations first, then the set's kernel condition and λᵀλ = 1.

        A homogeneous kernel row whose only entry is a non-zero constant forces its λ component to
        zero (e.g. the −I_n block of the output rows of a joint-form L, (3.27)); such components
        and rows are dropped, which for the 3-RRR forward set leaves the 6 × 6 block of (3.28).
        λ and −λ give the same q, so every configuration appears twice in λ-space. */
    struct SingularitySystem
    {
        SingularitySet set = SingularitySet::CSpace;
        solver::System system;         ///< the singularity system
        solver::System configuration;  ///< Φ and the extra equations alone: C (or its slice)
        int configurationVariables = 0;  ///< n_q: variables [0, n_q) of `system` are Φ's
        int configurationEquations = 0;  ///< equations [0, n) of `system` are `configuration`'s
        std::vector<int> lambda;              ///< indices of the λ components in `system`
        std::vector<std::string> lambdaMeaning;  ///< per λ: the column of L ("m.J4") or row ("row 3")
        std::vector<int> rates;               ///< IO: the m_u variables, II: the m_v variables
        bool transposed = false;              ///< the kernel condition is on Mᵀ (λ indexes rows of L)
        int eliminated = 0;                   ///< λ components forced to zero and dropped
        std::string kernelEquation;           ///< e.g. "L_y^T lambda = 0" (empty for CSpace)
        std::string description;              ///< what was added, with the book's equation numbers
    };

    /** Builds the system of `set` from a formulation of either YAML form: (2.7) Φ, L_y λ = 0,
        λᵀλ = 1; (2.8) with L_z; (2.12) RI: L_z λ = 0, λ = (m_v, m_p), m_vᵀm_v ≥ ε (3.21);
        (2.13) RO: L_y λ = 0, λ = (m_u, m_p), m_uᵀm_u ≥ ε (3.22); (2.14) IO: Lᵀλ = (m_u, 0, 0),
        m_uᵀm_u ≥ ε, the m_u ranges bounded by interval evaluation of L_uᵀλ over the box (Sect.
        3.3.2); (2.15) II: Lᵀλ = (0, m_v, 0), m_vᵀm_v ≥ ε; (2.16) RPM: L_p λ = 0; (2.17) IIM:
        Lᵀλ = 0; CSpace: Φ alone. λ ∈ [−1, 1]^k. Throws std::invalid_argument when the set needs
        inputs or outputs the file lacks, or when L_y / L_z is not square. */
    SingularitySystem buildSingularitySystem(const Formulation &formulation, SingularitySet set,
                                             const SingularitySystemOptions &options = {});
}
