#pragma once

#include <array>
#include <string>

namespace singularis::mechanisms
{
    /** The singularity sets of a non-redundant mechanism (book Sect. 2.1 and 2.3, Fig. 2.5) and the
        C-space itself.

        Forward (2.7) and Inverse (2.8) are the rank deficiencies of L_y and L_z; RI (2.12),
        RO (2.13), II (2.15), IO (2.14), RPM (2.16) and IIM (2.17) are Zlatanov's lower-level
        types; CSpace is Φ(q) = 0 alone. */
    enum class SingularitySet
    {
        Forward,
        Inverse,
        RI,
        RO,
        II,
        IO,
        RPM,
        IIM,
        CSpace
    };

    /** The eight singularity types (every set but CSpace), in the order of Sect. 2.1–2.3. */
    inline constexpr std::array<SingularitySet, 8> kSingularityTypes = {
        SingularitySet::Forward, SingularitySet::Inverse, SingularitySet::RI,  SingularitySet::RO,
        SingularitySet::II,      SingularitySet::IO,      SingularitySet::RPM, SingularitySet::IIM};

    /** "forward", "inverse", "RI", "RO", "II", "IO", "RPM", "IIM" or "cspace". */
    std::string toString(SingularitySet set);

    /** The set named by toString(), case-insensitively ("c-space" is accepted too); throws
        std::invalid_argument listing the valid names. */
    SingularitySet parseSingularitySet(const std::string &name);

    /** What the file must declare for the set to be defined: Forward and II are built from L_y and
        L_v (inputs), Inverse and IO from L_z and L_u (outputs); RI (m_v ≠ 0 in ker L_z), RO
        (m_u ≠ 0 in ker L_y) and RPM (inputs and outputs locked) need both; IIM and CSpace neither. */
    struct SingularitySetRequirements
    {
        bool inputs = false;
        bool outputs = false;
    };
    SingularitySetRequirements requirements(SingularitySet set);
}
