#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "singularis/solver/AffineElimination.h"
#include "singularis/solver/BranchAndPrune.h"

using namespace singularis::solver;

namespace
{
    Expression var(int i)
    {
        return Expression::variable(i);
    }

    double widestSide(const Box &box)
    {
        double w = 0.0;
        for (const auto &x : box)
            w = std::max(w, x.width());
        return w;
    }
}

TEST(Expression, SubstituteRebuildsWithTheGivenValues)
{
    // f(x0, x1) = sin(x0)·x1² / (1 + x0²) − √x1, with x0 := 2·y0 − y1 and x1 := y1 + 3.
    const Expression f = sin(var(0)) * pow(var(1), 2) / (1.0 + var(0) * var(0)) - sqrt(var(1));
    const Expression g = f.substitute({2.0 * var(0) - var(1), var(1) + 3.0});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 100; ++k)
    {
        const double y[2] = {u(rng), u(rng)};
        const double x[2] = {2.0 * y[0] - y[1], y[1] + 3.0};
        EXPECT_NEAR(g.evaluate(y), f.evaluate(x), 1e-12);
    }
    EXPECT_TRUE(f.substitute({1.0, 4.0}).isConstant());
    EXPECT_NEAR(f.substitute({1.0, 4.0}).constantValue(), std::sin(1.0) * 16.0 / 2.0 - 2.0, 1e-14);
    EXPECT_THROW(f.substitute({1.0}), std::out_of_range);
}

TEST(AffineElimination, PivotsOnTheLargestCoefficientSoEliminatedSidesStaySmall)
{
    // q − 17·u − 3 = 0: u = (q − 3)/17 is eliminated, not q; w − u = 0 then makes w u's twin.
    // p + q + r = 1 has three variables: eliminating by it would loosen the relaxation; it stays.
    System s;
    s.addVariable("p", {-2, 2});
    s.addVariable("q", {-20, 20});
    s.addVariable("u", {-1, 1});
    s.addVariable("w", {-1, 1});
    s.addVariable("r", {-1, 1});
    s.addEquation(var(1) - 17.0 * var(2) - 3.0, "leg");
    s.addEquation(var(3) - var(2), "twin");
    s.addEquation(var(0) + var(1) + var(4) - 1.0, "three variables");
    s.addEquation(var(0) * var(0) + var(1) * var(1) - 4.0, "circle");
    const AffineElimination e(s);
    ASSERT_EQ(e.numEliminated(), 2U);
    EXPECT_EQ(e.keptVariables(), (std::vector<int>{0, 1, 4}));
    EXPECT_EQ(e.reduced().numVariables(), 3U);
    EXPECT_EQ(e.reduced().numEquations(), 2U);
    EXPECT_EQ(e.reduced().equations()[0].function.polynomialDegree(), 1);
    const Box full = e.expand({{0.5, 0.6}, {1.0, 1.1}, {0.0, 0.1}});
    EXPECT_NEAR(full[2].lo, (1.0 - 3.0) / 17.0, 1e-15);
    EXPECT_NEAR(full[2].hi, (1.1 - 3.0) / 17.0, 1e-15);
    EXPECT_LE(full[2].lo, (1.0 - 3.0) / 17.0);  // outward rounded
    EXPECT_GE(full[2].hi, (1.1 - 3.0) / 17.0);
    EXPECT_EQ(full[3].lo, full[2].lo);
    int contributor = -1;
    EXPECT_NEAR(e.widestEliminatedSide({{0.5, 0.6}, {1.0, 1.3}, {0.0, 0.1}}, contributor), 0.3 / 17.0, 1e-15);
    EXPECT_EQ(contributor, 1);
}

TEST(AffineElimination, SolvesTheSameSetWithEveryVariableWithinSigma)
{
    // A circle x² + y² = 1 with w = 2x + 1 and v = 3 − 2w: σ bounds the eliminated sides too.
    System s;
    s.addVariable("x", {-2, 2});
    s.addVariable("y", {-2, 2});
    s.addVariable("w", {-5, 5});
    s.addVariable("v", {-20, 20});
    s.addEquation(var(2) - 2.0 * var(0) - 1.0, "w");
    s.addEquation(var(3) - 3.0 + 2.0 * var(2), "v");
    s.addEquation(var(0) * var(0) + var(1) * var(1) - 1.0, "circle");
    BranchAndPruneOptions options;
    options.sigma = 0.05;
    const BoxSet reduced = branchAndPrune(s, options);
    options.eliminateAffine = false;
    const BoxSet whole = branchAndPrune(s, options);
    ASSERT_TRUE(reduced.stats.complete);
    EXPECT_EQ(reduced.stats.eliminatedVariables, 2);
    EXPECT_EQ(whole.stats.eliminatedVariables, 0);
    EXPECT_EQ(reduced.variables, whole.variables);
    for (const auto &b : reduced.boxes)
    {
        ASSERT_EQ(b.box.size(), 4U);
        EXPECT_LE(widestSide(b.box), options.sigma);
    }
    for (int k = 0; k < 400; ++k)
    {
        const double t = 2.0 * M_PI * k / 400.0;
        const double x = std::cos(t), y = std::sin(t), w = 2.0 * x + 1.0, v = 3.0 - 2.0 * w;
        const double p[4] = {x, y, w, v};
        bool covered = false;
        for (const auto &b : reduced.boxes)
        {
            bool in = true;
            for (int i = 0; i < 4; ++i)
                in = in && b.box[i].lo - 1e-12 <= p[i] && p[i] <= b.box[i].hi + 1e-12;
            covered = covered || in;
        }
        EXPECT_TRUE(covered) << "t = " << t;
    }
    // Fewer variables to shrink: fewer LPs than the same search on the whole system.
    EXPECT_LT(reduced.stats.lpsSolved, whole.stats.lpsSolved);
}

TEST(AffineElimination, KeepsTheRangeOfAnEliminatedVariable)
{
    // 2x − y = 0 eliminates x = y/2 ∈ [−2, 2], but x ∈ [0, 0.25]: of y = ±0.3 only y = 0.3 stays.
    System s;
    s.addVariable("x", {0.0, 0.25});
    s.addVariable("y", {-4.0, 4.0});
    s.addEquation(2.0 * var(0) - var(1), "line");
    s.addEquation(var(1) * var(1) - 0.09, "roots");
    const AffineElimination e(s);
    ASSERT_EQ(e.numEliminated(), 1U);
    EXPECT_EQ(e.reduced().inequalities().size(), 2U);
    BranchAndPruneOptions options;
    options.sigma = 1e-3;
    const BoxSet set = branchAndPrune(s, options);
    ASSERT_FALSE(set.boxes.empty());
    for (const auto &b : set.boxes)
    {
        EXPECT_TRUE(b.box[0].contains(0.15)) << b.box[0].lo << " " << b.box[0].hi;
        EXPECT_TRUE(b.box[1].lo <= 0.3 + 1e-3 && 0.3 - 1e-3 <= b.box[1].hi);
    }
}

TEST(AffineElimination, DropsRedundantRowsAndKeepsInconsistentOnes)
{
    System s;
    s.addVariable("x", {-2, 2});
    s.addVariable("y", {-2, 2});
    s.addEquation(var(0) - var(1), "a");
    s.addEquation(2.0 * var(0) - 2.0 * var(1), "2a");
    s.addEquation(var(0) * var(0) + var(1) * var(1) - 2.0, "circle");
    const AffineElimination redundant(s);
    EXPECT_EQ(redundant.numEliminated(), 1U);
    EXPECT_EQ(redundant.reduced().numEquations(), 1U);
    BranchAndPruneOptions options;
    options.sigma = 1e-3;
    EXPECT_EQ(branchAndPrune(s, options).stats.certifiedBoxes, 2);  // (1, 1) and (−1, −1)

    s.addEquation(var(0) - var(1) - 0.5, "a + 1/2");
    const AffineElimination inconsistent(s);
    EXPECT_EQ(inconsistent.reduced().numEquations(), 2U);
    EXPECT_TRUE(branchAndPrune(s, options).boxes.empty());
}

TEST(AffineElimination, LeavesALinearSystemWithNoVariableLeftAlone)
{
    System s;
    s.addVariable("x", {-2, 2});
    s.addVariable("y", {-2, 2});
    s.addEquation(var(0) + var(1) - 1.0, "sum");
    s.addEquation(var(0) - var(1), "difference");
    EXPECT_EQ(AffineElimination(s).numEliminated(), 0U);
    BranchAndPruneOptions options;
    options.sigma = 1e-6;
    const BoxSet set = branchAndPrune(s, options);
    ASSERT_EQ(set.boxes.size(), 1U);
    EXPECT_TRUE(set.boxes[0].box[0].contains(0.5) && set.boxes[0].box[1].contains(0.5));
}

namespace
{
    /** The unit circle x² + y² = 1 written with a user variable r = 10·x, auxiliary or not. */
    System scaledCircle(bool auxiliary)
    {
        System s;
        s.addVariable("x", {-2, 2});
        s.addVariable("y", {-2, 2});
        const int r = s.addVariable("r", {-20, 20});
        s.setAuxiliary(r, auxiliary);
        s.addEquation(var(2) * var(2) / 100.0 + var(1) * var(1) - 1.0, "circle through r");
        s.addEquation(var(2) - 10.0 * var(0), "r = 10 x");
        return s;
    }
}

TEST(AffineElimination, EliminatesAnAuxiliaryVariableBeforeASizedOne)
{
    // r − 10·x = 0: by coefficient x would go; r is auxiliary, so r is the one defined.
    const System sizedSystem = scaledCircle(false), auxiliarySystem = scaledCircle(true);
    const AffineElimination sized(sizedSystem), auxiliary(auxiliarySystem);
    ASSERT_EQ(sized.numEliminated(), 1U);
    EXPECT_EQ(sized.keptVariables(), (std::vector<int>{1, 2}));
    ASSERT_EQ(auxiliary.numEliminated(), 1U);
    EXPECT_EQ(auxiliary.keptVariables(), (std::vector<int>{0, 1}));
    EXPECT_FALSE(auxiliary.reduced().variable(0).auxiliary);
    int contributor = -1;
    EXPECT_EQ(auxiliary.widestEliminatedSide({{-1, 1}, {-1, 1}}, contributor), 0.0);  // r does not count
}

TEST(BranchAndPrune, AuxiliarySidesAreNeitherBoundedBySigmaNorBisected)
{
    for (const bool eliminate : {true, false})
    {
        BranchAndPruneOptions options;
        options.sigma = 0.1;
        options.eliminateAffine = eliminate;
        const BoxSet sized = branchAndPrune(scaledCircle(false), options);
        const BoxSet auxiliary = branchAndPrune(scaledCircle(true), options);
        ASSERT_TRUE(sized.stats.complete && auxiliary.stats.complete);
        // σ bounds r too: x is cut ten times finer than y needs.
        double widestR = 0.0;
        for (const auto &b : sized.boxes)
        {
            EXPECT_LE(widestSide(b.box), 0.1);
            widestR = std::max(widestR, b.box[2].width());
        }
        for (const auto &b : auxiliary.boxes)
        {
            EXPECT_LE(std::max(b.box[0].width(), b.box[1].width()), 0.1);
            widestR = std::max(widestR, b.box[2].width());
        }
        EXPECT_GT(widestR, 0.1) << "eliminate " << eliminate;
        EXPECT_LT(2 * auxiliary.boxes.size(), sized.boxes.size()) << "eliminate " << eliminate;
        // Both cover the circle, r included.
        for (int k = 0; k < 360; ++k)
        {
            const double t = 2.0 * M_PI * (k + 0.5) / 360.0, p[3] = {std::cos(t), std::sin(t), 10.0 * std::cos(t)};
            for (const BoxSet *set : {&sized, &auxiliary})
                EXPECT_TRUE(std::any_of(set->boxes.begin(), set->boxes.end(), [&](const SolutionBox &b) {
                    for (int i = 0; i < 3; ++i)
                        if (p[i] < b.box[i].lo - 1e-9 || p[i] > b.box[i].hi + 1e-9)
                            return false;
                    return true;
                })) << "t = " << t << ", eliminate " << eliminate;
        }
    }
}
