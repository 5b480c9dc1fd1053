#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "singularis/solver/HC4.h"
#include "singularis/solver/IntervalArithmetic.h"
#include "singularis/solver/LinearRelaxation.h"
#include "singularis/solver/NewtonCertification.h"

using namespace singularis::solver;

namespace
{
    System circle()
    {
        System s;
        const Expression x = Expression::variable(s.addVariable("x", {-2, 2}));
        const Expression y = Expression::variable(s.addVariable("y", {-2, 2}));
        s.addEquation(x * x + y * y - 1.0);
        return s;
    }

    /** The initial box of the form with the original variables replaced by \e original and the
        auxiliaries by their interval operations (what a branch-and-prune child box holds). */
    Box extendedBox(const QuadraticForm &q, const Box &original)
    {
        Box box = q.initialBox();
        std::copy(original.begin(), original.end(), box.begin());
        const std::size_t n = q.numOriginalVariables();
        for (std::size_t k = 0; k < q.auxiliaries().size(); ++k)
        {
            const AuxiliaryVariable &a = q.auxiliaries()[k];
            const Interval x = a.first >= 0 ? box[static_cast<std::size_t>(a.first)] : Interval{};
            Interval w = box[n + k];
            switch (a.kind)
            {
                case AuxiliaryVariable::Kind::Square:
                    w = sqr(x);
                    break;
                case AuxiliaryVariable::Kind::Bilinear:
                    w = x * box[static_cast<std::size_t>(a.second)];
                    break;
                case AuxiliaryVariable::Kind::Sin:
                    w = sin(x);
                    break;
                case AuxiliaryVariable::Kind::Cos:
                    w = cos(x);
                    break;
                default:
                    break;
            }
            box[n + k] = intersect(box[n + k], w);
        }
        return box;
    }
}

TEST(HC4, ContractsTheCircleToItsExactProjection)
{
    const System s = circle();
    const QuadraticForm q(s);
    const HC4 hc4(q);
    EXPECT_EQ(hc4.numConstraints(), 3U);  // the circle, x² = p, y² = p'
    auto ws = hc4.createWorkspace();
    Box box = extendedBox(q, {{0.9, 2.0}, {-2.0, 2.0}});
    ASSERT_EQ(hc4.contract(box, *ws), Contraction::Contracted);
    EXPECT_NEAR(box[0].lo, 0.9, 1e-15);
    EXPECT_NEAR(box[0].hi, 1.0, 1e-12);
    EXPECT_GE(box[0].hi, 1.0);
    const double y = std::sqrt(1.0 - 0.81);
    EXPECT_NEAR(box[1].lo, -y, 1e-12);
    EXPECT_NEAR(box[1].hi, y, 1e-12);
    EXPECT_LE(box[1].lo, -y);
    // A box away from the circle is empty, and a second pass changes nothing.
    Box outside = extendedBox(q, {{1.1, 2.0}, {-2.0, 2.0}});
    EXPECT_EQ(hc4.contract(outside, *ws), Contraction::Empty);
    EXPECT_EQ(hc4.contract(box, *ws), Contraction::Unchanged);
}

TEST(HC4, InvertsTrigonometricFunctions)
{
    // cos θ = 0.5 with θ ∈ [0, 2]: θ = π/3.
    System s;
    const Expression t = Expression::variable(s.addVariable("t", {0, 2}));
    s.addEquation(cos(t) - 0.5);
    const QuadraticForm q(s);
    const HC4 hc4(q);
    auto ws = hc4.createWorkspace();
    Box box = q.initialBox();
    ASSERT_NE(hc4.contract(box, *ws), Contraction::Empty);
    EXPECT_LE(box[0].lo, std::acos(0.5));
    EXPECT_GE(box[0].hi, std::acos(0.5));
    EXPECT_LT(box[0].width(), 1e-12);
}

TEST(LinearRelaxation, ShrinksTheCircleBox)
{
    // The triangle relaxation of x² and y² on [0.5, 2]²: the LP bounds x by the chord of y².
    const System s = circle();
    const QuadraticForm q(s);
    // Every bound re-optimised on each pass: the default skips a bound that an earlier LP point of
    // the pass attains within 5% of the width, which stops the passes about 1% short.
    LinearRelaxationOptions exact;
    exact.skipTolerance = 0.0;
    const LinearRelaxation lp(q, exact);
    EXPECT_EQ(lp.numShrunkVariables(), 2U);  // x and y: the bounds of x² and y² feed nothing
    LinearRelaxationOptions all;
    all.allVariables = true;
    EXPECT_EQ(LinearRelaxation(q, all).numShrunkVariables(), 4U);
    auto ws = lp.createWorkspace();
    Box box = extendedBox(q, {{0.5, 2.0}, {0.5, 2.0}});
    ASSERT_EQ(lp.contract(box, *ws), Contraction::Contracted);
    // One pass: p_y ≥ y − 1/4 ≥ 1/4 (tangent at 0.5), so p_x ≤ 3/4 and x ≤ 1.
    EXPECT_LE(box[0].hi, 1.0 + 1e-8);
    EXPECT_GE(box[0].hi, 1.0);
    // Repeated passes with rebuilt tangents converge to the projection x ≤ √(3/4).
    for (int pass = 0; pass < 10 && lp.contract(box, *ws) == Contraction::Contracted; ++pass)
    {
    }
    EXPECT_LT(box[0].hi, std::sqrt(0.75) + 1e-3);
    EXPECT_GE(box[0].hi, std::sqrt(0.75));
    EXPECT_LE(box[0].lo, 0.5);
    EXPECT_GT(LinearRelaxation::counters(*ws).lpsSolved, 0);
    Box empty = extendedBox(q, {{0.8, 2.0}, {0.8, 2.0}});  // x² + y² ≥ 1.28
    EXPECT_EQ(lp.contract(empty, *ws), Contraction::Empty);
}

TEST(LinearRelaxation, NeverDiscardsABoxContainingASolution)
{
    // Random boxes around random points of random quadratic systems built to vanish there: the
    // contracted box must still contain the point, auxiliaries included.
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int contracted = 0;
    for (int trial = 0; trial < 30; ++trial)
    {
        System s;
        std::vector<Expression> x;
        std::vector<double> p;
        for (int i = 0; i < 4; ++i)
        {
            x.push_back(Expression::variable(s.addVariable("x" + std::to_string(i), {-3, 3})));
            p.push_back(2.0 * u(rng));
        }
        for (int e = 0; e < 3; ++e)
        {
            Expression f;
            for (int i = 0; i < 4; ++i)
                for (int j = i; j < 4; ++j)
                    f += u(rng) * x[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(j)] + 0.3 * u(rng) * x[static_cast<std::size_t>(i)];
            if (e == 0)
                f += u(rng) * x[0] * x[1] * x[2];
            s.addEquation(f - f.evaluate(p.data()));
        }
        const QuadraticForm q(s);
        const std::vector<double> point = q.extend(p.data());
        LinearRelaxationOptions lpOptions;
        lpOptions.allVariables = trial % 2 == 0;  // the auxiliaries too, half of the time
        const LinearRelaxation lp(q, lpOptions);
        const HC4 hc4(q);
        auto lpWs = lp.createWorkspace();
        auto hcWs = hc4.createWorkspace();
        for (int b = 0; b < 20; ++b)
        {
            Box original(4);
            const double scale = std::pow(10.0, -4.0 * unit(rng));  // widths from 1 down to 1e-4
            for (std::size_t i = 0; i < 4; ++i)
            {
                const double lo = p[i] - scale * unit(rng);
                original[i] = {lo, std::max(lo + scale * unit(rng), p[i])};
                if (b % 5 == 0)
                    original[i].lo = p[i];  // the point on a face of the box
            }
            Box box = extendedBox(q, original);
            const Contraction hr = hc4.contract(box, *hcWs);
            ASSERT_NE(hr, Contraction::Empty);
            const Contraction lr = lp.contract(box, *lpWs);
            ASSERT_NE(lr, Contraction::Empty) << "trial " << trial << " box " << b;
            contracted += lr == Contraction::Contracted ? 1 : 0;
            for (std::size_t i = 0; i < box.size(); ++i)
                ASSERT_TRUE(box[i].contains(point[i]))
                    << q.variableNames()[i] << " = " << point[i] << " left [" << box[i].lo << ", " << box[i].hi << "]";
        }
    }
    EXPECT_GT(contracted, 50);
}

TEST(LinearRelaxation, LeavesTheBoxUnchangedWhenNoLPIsOptimal)
{
    const System s = circle();
    const QuadraticForm q(s);
    LinearRelaxationOptions options;
    options.maxIterations = 0;
    const LinearRelaxation lp(q, options);
    auto ws = lp.createWorkspace();
    const Box before = extendedBox(q, {{0.5, 2.0}, {0.5, 2.0}});
    Box box = before;
    const Contraction result = lp.contract(box, *ws);
    const auto &c = LinearRelaxation::counters(*ws);
    EXPECT_GT(c.lpsFailed, 0);
    if (c.lpsFailed == c.lpsSolved)
    {
        EXPECT_EQ(result, Contraction::Unchanged);
        for (std::size_t i = 0; i < box.size(); ++i)
        {
            EXPECT_EQ(box[i].lo, before[i].lo);
            EXPECT_EQ(box[i].hi, before[i].hi);
        }
    }
}

TEST(NewtonCertification, AcceptsABoxAroundARootOnly)
{
    System s;
    const Expression x = Expression::variable(s.addVariable("x", {-2, 2}));
    const Expression y = Expression::variable(s.addVariable("y", {-2, 2}));
    s.addEquation(x * x + y * y - 1.0);
    s.addEquation(x - y);
    const double r = std::sqrt(0.5);
    EXPECT_TRUE(certifyByNewton(s, {{r - 1e-3, r + 2e-3}, {r - 2e-3, r + 1e-3}}));
    EXPECT_FALSE(certifyByNewton(s, {{r + 1e-3, r + 2e-3}, {r + 1e-3, r + 2e-3}}));  // root just outside
    EXPECT_FALSE(certifyByNewton(s, {{1.5, 1.6}, {-1.6, -1.5}}));
}
