#include "Portrait.h"

namespace singularis::apps
{
    std::string singularityColour(mechanisms::SingularitySet set)
    {
        using S = mechanisms::SingularitySet;
        switch (set)
        {
            case S::Forward:
                return "#d62728";
            case S::Inverse:
                return "#1f77b4";
            case S::RI:
                return "#2ca02c";
            case S::IO:
                return "#76c76f";
            case S::RO:
                return "#b2182b";
            case S::II:
                return "#f08080";
            case S::RPM:
                return "#ff7f0e";
            case S::IIM:
                return "#9467bd";
            case S::CSpace:
                return "#7f7f7f";
        }
        return "#000000";
    }
}
