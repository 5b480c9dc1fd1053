#pragma once

#include <string>

#include "Portrait.h"

namespace singularis::apps
{
    /** The portrait as a standalone SVG document: for 2 axes one plot, for 3 axes the three
        orthogonal views (a, b), (a, c), (b, c) side by side. Each plot has a frame, ticks at round
        values with labels and the axis names; boxes are filled rectangles in their layer's colour
        (at least 1.5 px wide, so that the boxes of isolated points stay visible), clipped to the
        axis extents; a legend names the layers. Throws std::invalid_argument unless there are 2 or
        3 axes. */
    std::string portraitSvg(const Portrait &portrait);
}
