#include "singularis/solver/IntervalArithmetic.h"

#include <algorithm>
#include <cfloat>

#include "singularis/solver/IntegerPower.h"

namespace singularis::solver
{
    namespace
    {
        constexpr double kTwoPi = 6.283185307179586;
        constexpr double kHalfPi = 1.5707963267948966;
        constexpr double kPi = 3.141592653589793;

        /** \brief Endpoint product with 0 · ∞ = 0 (the limit of a product of bounded factors). */
        double times(double x, double y)
        {
            return x == 0.0 || y == 0.0 ? 0.0 : x * y;
        }

        /** \brief Endpoint quotient with ∞ / ∞ = 0; the other endpoint pairs supply the extremes. */
        double over(double x, double y)
        {
            const double q = x / y;
            return std::isnan(q) ? 0.0 : q;
        }

        /** \brief \e x moved down by \e k relative machine epsilons (for error bounds of k roundings). */
        double widenDown(double x, int k)
        {
            return x - std::abs(x) * (k * DBL_EPSILON) - DBL_TRUE_MIN;
        }

        double widenUp(double x, int k)
        {
            return x + std::abs(x) * (k * DBL_EPSILON) + DBL_TRUE_MIN;
        }

        /** \brief True if some phase + 2kπ lies in [lo, hi], with a tolerance that errs towards
            "yes" (including an extremum only widens the enclosure). */
        bool containsPhase(double lo, double hi, double phase)
        {
            const double tolerance = 1e-12 * std::max({1.0, std::abs(lo), std::abs(hi)});
            const double k = std::ceil((lo - tolerance - phase) / kTwoPi);
            return phase + k * kTwoPi <= hi + tolerance;
        }

        /** \brief Range of sin (shift 0) or cos (shift π/2, cos x = sin(x + π/2)) over \e a. */
        Interval periodic(const Interval &a, bool cosine)
        {
            if (isEmpty(a))
                return emptyInterval();
            // Beyond 1e6 rad the phase test loses its accuracy; so does a width of a period.
            if (!(a.hi - a.lo < kTwoPi) || std::max(std::abs(a.lo), std::abs(a.hi)) > 1e6)
                return {-1.0, 1.0};
            const double f1 = cosine ? std::cos(a.lo) : std::sin(a.lo);
            const double f2 = cosine ? std::cos(a.hi) : std::sin(a.hi);
            Interval r{std::max(-1.0, roundDown(roundDown(std::min(f1, f2)))),
                       std::min(1.0, roundUp(roundUp(std::max(f1, f2))))};
            const double maxPhase = cosine ? 0.0 : kHalfPi;
            const double minPhase = cosine ? kPi : -kHalfPi;
            if (containsPhase(a.lo, a.hi, maxPhase))
                r.hi = 1.0;
            if (containsPhase(a.lo, a.hi, minPhase))
                r.lo = -1.0;
            return r;
        }
    }  // namespace

    Interval operator+(const Interval &a, const Interval &b)
    {
        if (isEmpty(a) || isEmpty(b))
            return emptyInterval();
        return {roundDown(a.lo + b.lo), roundUp(a.hi + b.hi)};
    }

    Interval operator-(const Interval &a, const Interval &b)
    {
        if (isEmpty(a) || isEmpty(b))
            return emptyInterval();
        return {roundDown(a.lo - b.hi), roundUp(a.hi - b.lo)};
    }

    Interval operator-(const Interval &a)
    {
        return {-a.hi, -a.lo};
    }

    Interval operator*(const Interval &a, const Interval &b)
    {
        if (isEmpty(a) || isEmpty(b))
            return emptyInterval();
        const double p1 = times(a.lo, b.lo);
        const double p2 = times(a.lo, b.hi);
        const double p3 = times(a.hi, b.lo);
        const double p4 = times(a.hi, b.hi);
        return {roundDown(std::min({p1, p2, p3, p4})), roundUp(std::max({p1, p2, p3, p4}))};
    }

    Interval operator*(double c, const Interval &a)
    {
        if (isEmpty(a))
            return emptyInterval();
        if (c == 0.0)
            return {0.0, 0.0};
        const double p1 = times(c, a.lo);
        const double p2 = times(c, a.hi);
        return {roundDown(std::min(p1, p2)), roundUp(std::max(p1, p2))};
    }

    Interval operator/(const Interval &a, const Interval &b)
    {
        if (isEmpty(a) || isEmpty(b))
            return emptyInterval();
        if (b.contains(0.0))
            return entireInterval();
        const double q1 = over(a.lo, b.lo);
        const double q2 = over(a.lo, b.hi);
        const double q3 = over(a.hi, b.lo);
        const double q4 = over(a.hi, b.hi);
        return {roundDown(std::min({q1, q2, q3, q4})), roundUp(std::max({q1, q2, q3, q4}))};
    }

    Interval sqr(const Interval &a)
    {
        if (isEmpty(a))
            return emptyInterval();
        const double l = std::abs(a.lo);
        const double h = std::abs(a.hi);
        const double top = roundUp(std::max(l, h) * std::max(l, h));
        if (a.contains(0.0))
            return {0.0, top};
        const double m = std::min(l, h);
        return {std::max(0.0, roundDown(m * m)), top};
    }

    Interval pow(const Interval &a, int n)
    {
        if (isEmpty(a))
            return emptyInterval();
        if (n == 0)
            return {1.0, 1.0};
        if (n == 1)
            return a;
        if (n == 2)
            return sqr(a);
        // Repeated squaring performs fewer than n roundings, each of relative error ≤ ε/2.
        if (n % 2 != 0)
            return {widenDown(integerPower(a.lo, n), n), widenUp(integerPower(a.hi, n), n)};
        const double l = std::abs(a.lo);
        const double h = std::abs(a.hi);
        const double top = widenUp(integerPower(std::max(l, h), n), n);
        if (a.contains(0.0))
            return {0.0, top};
        return {std::max(0.0, widenDown(integerPower(std::min(l, h), n), n)), top};
    }

    Interval sin(const Interval &a)
    {
        return periodic(a, false);
    }

    Interval cos(const Interval &a)
    {
        return periodic(a, true);
    }

    Interval sqrt(const Interval &a)
    {
        const Interval d = intersect(a, {0.0, kInfinity});
        if (isEmpty(d))
            return emptyInterval();
        return {std::max(0.0, roundDown(roundDown(std::sqrt(d.lo)))), roundUp(roundUp(std::sqrt(d.hi)))};
    }
}
