#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "singularis/solver/Interval.h"

namespace singularis::solver
{
    /** \brief Outward-rounded interval arithmetic on Interval.

        Every operation returns an enclosure of the exact range: the result of each floating-point
        endpoint computation (round to nearest) is moved one ulp outwards (std::nextafter's value,
        computed inline on the bit pattern: the solver's HC4 spends a tenth of its time there with
        the libm call), two ulps for the library functions sin, cos and sqrt. An interval with lo > hi (or a NaN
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

    /** \brief The smallest double above \e x: std::nextafter(x, ∞) (∞ and NaN are kept). The
        IEEE 754 bit pattern of a double, read as an integer, is monotonic in |x|, so the next
        double up is one integer step away from zero for x > 0 and towards zero for x < 0. */
    inline double roundUp(double x)
    {
        if (!(x < kInfinity))
            return x;  // +∞ or NaN
        if (x == 0.0)
            return std::numeric_limits<double>::denorm_min();
        std::uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        bits = x > 0.0 ? bits + 1 : bits - 1;
        std::memcpy(&x, &bits, sizeof bits);
        return x;
    }

    /** \brief The largest double below \e x: std::nextafter(x, −∞) (−∞ and NaN are kept). */
    inline double roundDown(double x)
    {
        return -roundUp(-x);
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
