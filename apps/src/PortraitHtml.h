#pragma once

#include <string>

#include "Portrait.h"

namespace singularis::apps
{
    /** A self-contained HTML page (inline JavaScript on a 2-D canvas, no external resources)
        showing a 3-axis portrait in perspective-free 3-D: the boxes are drawn as wireframes (as
        centre dots above 20000 boxes, or with the E key), the axis cube carries the names and
        extents; dragging rotates, the wheel zooms. Throws std::invalid_argument unless there are
        3 axes. */
    std::string portraitHtml(const Portrait &portrait);
}
