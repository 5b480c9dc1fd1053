#pragma once

#include <string>
#include <vector>

#include "singularis/mechanisms/SingularitySet.h"
#include "singularis/solver/Interval.h"

namespace singularis::apps
{
    /** One axis of a portrait (Sect. 3.4): a named coordinate or a variable, with its extent. */
    struct PortraitAxis
    {
        std::string name;
        solver::Interval range;
    };

    /** A box projected on the axes of a portrait: one interval per axis. */
    using ProjectedBox = std::vector<solver::Interval>;

    /** The boxes of one set, drawn in one colour. */
    struct PortraitLayer
    {
        std::string label;
        std::string colour;  ///< CSS colour, e.g. "#d62728"
        std::vector<ProjectedBox> boxes;
    };

    /** A portrait: the projection of box sets on 2 or 3 axes. */
    struct Portrait
    {
        std::string title;
        std::vector<PortraitAxis> axes;
        std::vector<PortraitLayer> layers;
    };

    /** The book's colour code (Sect. 3.4, 3.5.3): forward red, inverse blue, RI and IO greens,
        RO and II reds, RPM orange; IIM purple and the C-space grey. */
    std::string singularityColour(mechanisms::SingularitySet set);
}
