#pragma once

#include <algorithm>

namespace singularis::solver
{
    /** A closed real interval [lo, hi]; the range of one variable of a box. */
    struct Interval
    {
        double lo = 0.0;
        double hi = 0.0;

        double width() const
        {
            return hi - lo;
        }
        double mid() const
        {
            return 0.5 * (lo + hi);
        }
        bool contains(double x) const
        {
            return lo <= x && x <= hi;
        }
        double clamp(double x) const
        {
            return std::clamp(x, lo, hi);
        }
    };
}
