#include "singularis/mechanisms/Mechanism.h"

namespace singularis::mechanisms
{
    const char *toString(JointType type)
    {
        switch (type)
        {
            case JointType::Revolute:
                return "revolute";
            case JointType::Prismatic:
                return "prismatic";
            case JointType::Spherical:
                return "spherical";
            case JointType::Universal:
                return "universal";
        }
        return "?";
    }

    int Joint::degreesOfFreedom() const
    {
        switch (type)
        {
            case JointType::Universal:
                return 2;
            case JointType::Spherical:
                return 3;
            default:
                return 1;
        }
    }

    int Mechanism::linkIndex(const std::string &linkName) const
    {
        for (std::size_t i = 0; i < links.size(); ++i)
            if (links[i] == linkName)
                return static_cast<int>(i);
        return -1;
    }

    int Mechanism::grueblerMobility() const
    {
        const int d = planar ? 3 : 6;
        int m = d * (static_cast<int>(links.size()) - 1);
        for (const auto &j : joints)
            m -= d - j.degreesOfFreedom();
        return m;
    }

    int Mechanism::outputDimension() const
    {
        switch (output.type)
        {
            case Output::Type::None:
                return 0;
            case Output::Type::Point:
                return planar ? 2 : 3;
            case Output::Type::Pose:
                return planar ? 3 : 6;
        }
        return 0;
    }

    int Mechanism::actuatedCount() const
    {
        int n = 0;
        for (const auto &j : joints)
            n += j.actuated ? 1 : 0;
        return n;
    }
}
