#include <cmath>
#include <random>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "singularis/solver/IntervalArithmetic.h"
#include "singularis/solver/IntervalEvaluation.h"

using namespace singularis::solver;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    /** A random expression tree over x0, x1, x2 using every node kind. */
    Expression randomExpression(std::mt19937 &rng, int depth)
    {
        std::uniform_int_distribution<int> pick(0, depth <= 0 ? 1 : 10);
        std::uniform_real_distribution<double> constant(-3.0, 3.0);
        switch (pick(rng))
        {
            case 0:
                return constant(rng);
            case 1:
                return Expression::variable(std::uniform_int_distribution<int>(0, 2)(rng));
            case 2:
            case 3:
                return randomExpression(rng, depth - 1) + randomExpression(rng, depth - 1);
            case 4:
                return randomExpression(rng, depth - 1) - randomExpression(rng, depth - 1);
            case 5:
            case 6:
                return randomExpression(rng, depth - 1) * randomExpression(rng, depth - 1);
            case 7:
                return randomExpression(rng, depth - 1) / randomExpression(rng, depth - 1);
            case 8:
                return pow(randomExpression(rng, depth - 1), std::uniform_int_distribution<int>(2, 5)(rng));
            case 9:
                return std::uniform_int_distribution<int>(0, 1)(rng) ? sin(randomExpression(rng, depth - 1)) :
                                                                      cos(randomExpression(rng, depth - 1));
            default:
                return sqrt(randomExpression(rng, depth - 1));
        }
    }
}

TEST(IntervalEvaluation, EnclosesSampledValuesOfRandomExpressions)
{
    std::mt19937 rng(20170101);
    std::uniform_real_distribution<double> corner(-4.0, 4.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int checked = 0;
    for (int trial = 0; trial < 400; ++trial)
    {
        const Expression e = randomExpression(rng, 4);
        Box box(3);
        for (auto &x : box)
        {
            const double a = corner(rng);
            const double w = trial % 3 == 0 ? 1e-3 : 2.0 * unit(rng);
            x = {a, a + w};
        }
        const Interval range = evaluateInterval(e, box);
        for (int s = 0; s < 200; ++s)
        {
            double x[3];
            for (int i = 0; i < 3; ++i)
                x[i] = box[static_cast<std::size_t>(i)].lo + unit(rng) * box[static_cast<std::size_t>(i)].width();
            const double v = e.evaluate(x);
            if (!std::isfinite(v))
                continue;  // outside the domain of sqrt, or a pole
            ++checked;
            ASSERT_TRUE(range.lo <= v && v <= range.hi)
                << e.toString({"x0", "x1", "x2"}) << " = " << v << " at (" << x[0] << ", " << x[1] << ", " << x[2]
                << ") outside [" << range.lo << ", " << range.hi << "]";
        }
    }
    EXPECT_GT(checked, 40000);
}

TEST(IntervalEvaluation, ElementaryFunctionsAreTightAndSafe)
{
    const Expression x = Expression::variable(0);
    const auto eval = [&](const Expression &e, Interval b) { return evaluateInterval(e, Box{b}); };

    Interval r = eval(sin(x), {0.0, kPi});
    EXPECT_LE(r.lo, 0.0);
    EXPECT_GT(r.lo, -1e-15);
    EXPECT_EQ(r.hi, 1.0);

    r = eval(cos(x), {-0.1, 0.1});
    EXPECT_EQ(r.hi, 1.0);
    EXPECT_NEAR(r.lo, std::cos(0.1), 1e-15);
    EXPECT_LE(r.lo, std::cos(0.1));

    r = eval(cos(x), {2.0, 4.0});  // contains π: the minimum −1
    EXPECT_EQ(r.lo, -1.0);
    EXPECT_NEAR(r.hi, std::cos(2.0), 1e-15);

    r = eval(sin(x), {-10.0, 10.0});
    EXPECT_EQ(r.lo, -1.0);
    EXPECT_EQ(r.hi, 1.0);

    r = eval(sqrt(x), {-1.0, 4.0});  // clipped to the domain
    EXPECT_EQ(r.lo, 0.0);
    EXPECT_NEAR(r.hi, 2.0, 1e-15);
    EXPECT_GE(r.hi, 2.0);
    EXPECT_TRUE(isEmpty(eval(sqrt(x), {-2.0, -1.0})));

    r = eval(1.0 / x, {-1.0, 1.0});
    EXPECT_EQ(r.lo, -kInfinity);
    EXPECT_EQ(r.hi, kInfinity);
    r = eval(1.0 / x, {2.0, 4.0});
    EXPECT_NEAR(r.lo, 0.25, 1e-15);
    EXPECT_NEAR(r.hi, 0.5, 1e-15);

    r = eval(pow(x, 2), {-2.0, 1.0});
    EXPECT_EQ(r.lo, 0.0);
    EXPECT_NEAR(r.hi, 4.0, 1e-14);
    r = eval(pow(x, 3), {-2.0, 1.0});
    EXPECT_NEAR(r.lo, -8.0, 1e-14);
    EXPECT_LE(r.lo, -8.0);
    EXPECT_GE(r.hi, 1.0);
    r = eval(pow(x, 4), {1.0, 2.0});
    EXPECT_LE(r.lo, 1.0);
    EXPECT_GE(r.hi, 16.0);

    // The natural extension of x − x is [−w, w] (dependency), and contains 0.
    r = eval(x - x, {1.0, 3.0});
    EXPECT_LE(r.lo, -2.0);
    EXPECT_GE(r.hi, 2.0);
}

TEST(IntervalEvaluation, RoundsOutwards)
{
    // 3·fl(1/3) is not a double: the enclosure must strictly contain it.
    const double third = 1.0 / 3.0;
    const Interval r = evaluateInterval(3.0 * Expression::variable(0), Box{{third, third}});
    const long double exact = 3.0L * static_cast<long double>(third);
    EXPECT_LT(static_cast<long double>(r.lo), exact);
    EXPECT_GT(static_cast<long double>(r.hi), exact);
    EXPECT_LT(r.hi - r.lo, 1e-15);

    const Interval s = Interval{0.1, 0.1} + Interval{0.2, 0.2};
    const long double sum = static_cast<long double>(0.1) + static_cast<long double>(0.2);  // exact
    EXPECT_LT(static_cast<long double>(s.lo), sum);
    EXPECT_GT(static_cast<long double>(s.hi), sum);
}

TEST(IntervalEvaluation, RejectsATooSmallBox)
{
    const Expression e = Expression::variable(0) + Expression::variable(2);
    EXPECT_THROW(evaluateInterval(e, Box(2, Interval{0.0, 1.0})), std::out_of_range);
    EXPECT_NO_THROW(evaluateInterval(e, Box(3, Interval{0.0, 1.0})));
    EXPECT_EQ(evaluateInterval(5.0, Box{}).lo, 5.0);
}

TEST(IntervalEvaluation, OutwardRoundingIsNextafter)
{
    // roundUp/roundDown step on the bit pattern; they must agree with std::nextafter everywhere,
    // including zeros, subnormals, the largest finite doubles and the infinities.
    const double tiny = std::numeric_limits<double>::denorm_min(), huge = std::numeric_limits<double>::max();
    std::vector<double> values{0.0, -0.0, tiny, -tiny, 2.0 * tiny, std::numeric_limits<double>::min(),
                               -std::numeric_limits<double>::min(), 1.0, -1.0, huge, -huge, kInfinity, -kInfinity};
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> exponent(-300.0, 300.0);
    for (int i = 0; i < 2000; ++i)
        values.push_back((i % 2 ? -1.0 : 1.0) * std::pow(10.0, exponent(rng)));
    for (double x : values)
    {
        EXPECT_EQ(roundUp(x), std::nextafter(x, kInfinity)) << x;
        EXPECT_EQ(roundDown(x), std::nextafter(x, -kInfinity)) << x;
    }
    EXPECT_TRUE(std::isnan(roundUp(std::nan(""))));
    EXPECT_TRUE(std::isnan(roundDown(std::nan(""))));
}
