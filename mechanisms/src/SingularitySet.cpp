#include "singularis/mechanisms/SingularitySet.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace singularis::mechanisms
{
    std::string toString(SingularitySet set)
    {
        switch (set)
        {
            case SingularitySet::Forward:
                return "forward";
            case SingularitySet::Inverse:
                return "inverse";
            case SingularitySet::RI:
                return "RI";
            case SingularitySet::RO:
                return "RO";
            case SingularitySet::II:
                return "II";
            case SingularitySet::IO:
                return "IO";
            case SingularitySet::RPM:
                return "RPM";
            case SingularitySet::IIM:
                return "IIM";
            case SingularitySet::CSpace:
                return "cspace";
        }
        return {};
    }

    SingularitySet parseSingularitySet(const std::string &name)
    {
        auto lower = [](std::string s) {
            std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
            return s;
        };
        const std::string key = lower(name);
        if (key == "c-space")
            return SingularitySet::CSpace;
        for (const SingularitySet set : kSingularityTypes)
            if (lower(toString(set)) == key)
                return set;
        if (key == lower(toString(SingularitySet::CSpace)))
            return SingularitySet::CSpace;
        throw std::invalid_argument("unknown singularity set '" + name +
                                    "': expected forward, inverse, RI, RO, II, IO, RPM, IIM or cspace");
    }

    SingularitySetRequirements requirements(SingularitySet set)
    {
        switch (set)
        {
            case SingularitySet::Forward:
            case SingularitySet::II:
                return {true, false};
            case SingularitySet::Inverse:
            case SingularitySet::IO:
                return {false, true};
            case SingularitySet::RI:
            case SingularitySet::RO:
            case SingularitySet::RPM:
                return {true, true};
            case SingularitySet::IIM:
            case SingularitySet::CSpace:
                return {false, false};
        }
        return {};
    }
}
