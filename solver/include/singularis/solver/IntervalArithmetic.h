#pragma once

#include <cmath>
#include <limits>

#include "singularis/solver/Interval.h"

namespace singularis::solver
{
    /** \brief Outward-rounded interval arithmetic on Interval.

        Every operation returns an enclosure of the exact range: the result of each floating-point
        endpoint computation (round to nearest) is moved one ulp outwards with std::nextafter,
        two ulps for the library functions sin, cos and sqrt. An interval with lo > hi (or a NaN
        endpoint) is empty; operations on empty intervals return an empty interval. Infinite
        endpoints are allowed (0 · ∞ is taken as 0). */

    constexpr double kInfinity = std::numeric_limits<double>::infinity();

    /** \brief The whole real line [−∞, ∞]. */
    inline Interval entireInterval()
    {
        return {-kInfinity, kInfinity};
    }

    /** \brief A canonical empty interval [∞, −∞]. */
    inline Interval emptyInterval()
    {
        return {kInfinity, -kInfinity};
    }

    /** \brief True when \e a holds no point (lo > hi or a NaN endpoint). */
    inline bool isEmpty(const Interval &a)
    {
        return !(a.lo <= a.hi);
    }

    /** \brief The largest double below \e x (exact for ±∞). */
    inline double roundDown(double x)
    {
        return std::nextafter(x, -kInfinity);
    }

    /** \brief The smallest double above \e x (exact for ±∞). */
    inline double roundUp(double x)
    {
        return std::nextafter(x, kInfinity);
    }

    /** \brief [a.lo, a.hi] ∩ [b.lo, b.hi]; possibly empty. */
    inline Interval intersect(const Interval &a, const Interval &b)
    {
        return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
    }

    /** \brief Smallest interval containing \e a and \e b. */
    inline Interval hull(const Interval &a, const Interval &b)
    {
        if (isEmpty(a))
            return b;
        if (isEmpty(b))
            return a;
        return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
    }

    /** \brief Largest absolute value of a point of \e a. */
    inline double magnitude(const Interval &a)
    {
        return std::max(std::abs(a.lo), std::abs(a.hi));
    }

    Interval operator+(const Interval &a, const Interval &b);
    Interval operator-(const Interval &a, const Interval &b);
    Interval operator-(const Interval &a);
    Interval operator*(const Interval &a, const Interval &b);
    Interval operator*(double c, const Interval &a);

    /** \brief a / b; the whole line when 0 ∈ b (a quotient by a non-zero-free interval). */
    Interval operator/(const Interval &a, const Interval &b);

    /** \brief {x² : x ∈ a}, tighter than a · a when 0 ∈ a. */
    Interval sqr(const Interval &a);

    /** \brief {xⁿ : x ∈ a} for n ≥ 0. */
    Interval pow(const Interval &a, int n);

    Interval sin(const Interval &a);
    Interval cos(const Interval &a);

    /** \brief √ over a ∩ [0, ∞): the part of \e a outside the domain is clipped away; empty when
        a < 0. */
    Interval sqrt(const Interval &a);
}
