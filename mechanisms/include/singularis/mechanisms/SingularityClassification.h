#pragma once

#include <vector>

#include <Eigen/Core>

#include "singularis/mechanisms/Formulation.h"
#include "singularis/mechanisms/SingularitySet.h"

namespace singularis::mechanisms
{
    /** The singularity types a configuration q ∈ C satisfies, numerically, from the definitions of
        Sect. 2.1 and 2.3 applied to L(q):

        - forward: σ_min(L_y) ≈ 0; inverse: σ_min(L_z) ≈ 0;
        - RI: some (m_v, m_p) ∈ ker L_z has m_v ≠ 0; RO: some (m_u, m_p) ∈ ker L_y has m_u ≠ 0;
        - II: some λ ∈ ker L_yᵀ has L_vᵀλ ≠ 0; IO: some λ ∈ ker L_zᵀ has L_uᵀλ ≠ 0;
        - RPM: ker L_p ≠ 0; IIM: rank L < rows (dim ker L > n).

        A singular value counts as zero when it is ≤ tolerance · σ_max(L); a block of an
        orthonormal kernel basis is non-zero when its largest singular value exceeds √tolerance
        (times σ_max(L) for L_vᵀλ, L_uᵀλ). Types whose blocks the file does not define (no inputs or
        no outputs, see requirements()) are never reported. The result follows the order of
        kSingularityTypes. */
    std::vector<SingularitySet> classifyConfiguration(const Formulation &formulation, const Eigen::VectorXd &q,
                                                      double tolerance = 1e-7);
}
