#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "singularis/mechanisms/MechanismFile.h"
#include "singularis/solver/BranchAndPrune.h"
#include "singularis/solver/Newton.h"

using namespace singularis::solver;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    bool contains(const Box &box, const std::vector<double> &p, double tolerance)
    {
        for (std::size_t i = 0; i < p.size(); ++i)
            if (!(box[i].lo - tolerance <= p[i] && p[i] <= box[i].hi + tolerance))
                return false;
        return true;
    }

    bool covered(const BoxSet &set, const std::vector<double> &p, double tolerance = 1e-9)
    {
        for (const auto &b : set.boxes)
            if (contains(b.box, p, tolerance))
                return true;
        return false;
    }

    double diagonal(const Box &box)
    {
        double d = 0.0;
        for (const auto &x : box)
            d += x.width() * x.width();
        return std::sqrt(d);
    }

    /** Groups boxes that overlap or touch in the projection on \e dims (union-find). */
    std::vector<std::vector<std::size_t>> clusters(const BoxSet &set, const std::vector<int> &dims)
    {
        const std::size_t n = set.boxes.size();
        std::vector<std::size_t> parent(n);
        std::iota(parent.begin(), parent.end(), 0);
        const auto find = [&](std::size_t i)
        {
            while (parent[i] != i)
                i = parent[i] = parent[parent[i]];
            return i;
        };
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j)
            {
                bool touch = true;
                for (int d : dims)
                {
                    const Interval &a = set.boxes[i].box[static_cast<std::size_t>(d)];
                    const Interval &b = set.boxes[j].box[static_cast<std::size_t>(d)];
                    touch = touch && a.lo <= b.hi + 1e-12 && b.lo <= a.hi + 1e-12;
                }
                if (touch)
                    parent[find(i)] = find(j);
            }
        std::map<std::size_t, std::vector<std::size_t>> groups;
        for (std::size_t i = 0; i < n; ++i)
            groups[find(i)].push_back(i);
        std::vector<std::vector<std::size_t>> out;
        for (auto &[root, members] : groups)
            out.push_back(std::move(members));
        return out;
    }

    std::vector<double> centre(const Box &box)
    {
        std::vector<double> c;
        for (const auto &x : box)
            c.push_back(x.mid());
        return c;
    }

    void expectAllBoxesSmall(const BoxSet &set, double sigma)
    {
        for (const auto &b : set.boxes)
            for (const auto &x : b.box)
                EXPECT_LE(x.width(), sigma);
    }

    /** The forward singularity system of the 3-slider (2.18): Φ = 0, L_y λ = 0, ‖λ‖ = 1. */
    System threeSliderForward(double l1, double l2)
    {
        System s;
        const Expression yA = Expression::variable(s.addVariable("yA", {-2, 2}));
        const Expression yB = Expression::variable(s.addVariable("yB", {-2, 2}));
        const Expression xC = Expression::variable(s.addVariable("xC", {-2, 2}));
        const Expression l1v = Expression::variable(s.addVariable("lambda1", {-1.5, 1.5}));
        const Expression l2v = Expression::variable(s.addVariable("lambda2", {-1.5, 1.5}));
        s.addEquation(yA * yA + xC * xC - l1 * l1, "(2.18) A");
        s.addEquation(yB * yB + xC * xC - l2 * l2, "(2.18) B");
        // L_y = [0 2xC; 2yB 2xC]
        s.addEquation(2.0 * xC * l2v, "L_y row 1");
        s.addEquation(2.0 * yB * l1v + 2.0 * xC * l2v, "L_y row 2");
        s.addEquation(l1v * l1v + l2v * l2v - 1.0, "unit lambda");
        return s;
    }

    /** Cluster centres of the (yA, yB, xC) projection, each matched to one expected point. */
    void expectClustersAt(const BoxSet &set, const std::vector<std::vector<double>> &expected)
    {
        const auto groups = clusters(set, {0, 1, 2});
        ASSERT_EQ(groups.size(), expected.size());
        std::vector<int> hits(expected.size(), 0);
        for (const auto &g : groups)
        {
            std::vector<double> mean(3, 0.0);
            for (std::size_t i : g)
                for (int d = 0; d < 3; ++d)
                    mean[static_cast<std::size_t>(d)] += set.boxes[i].box[static_cast<std::size_t>(d)].mid() / static_cast<double>(g.size());
            int matched = -1;
            for (std::size_t e = 0; e < expected.size(); ++e)
            {
                double d2 = 0.0;
                for (int d = 0; d < 3; ++d)
                    d2 += std::pow(mean[static_cast<std::size_t>(d)] - expected[e][static_cast<std::size_t>(d)], 2);
                if (std::sqrt(d2) < 0.05)
                    matched = static_cast<int>(e);
            }
            ASSERT_GE(matched, 0) << "a cluster at (" << mean[0] << ", " << mean[1] << ", " << mean[2] << ")";
            ++hits[static_cast<std::size_t>(matched)];
        }
        for (int h : hits)
            EXPECT_EQ(h, 1);
    }

    /** A random system of quadratic equations with a planted root x* (book-style (3.20) input). */
    System plantedQuadratic(std::mt19937 &rng, int variables, int equations, std::vector<double> &root)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        System s;
        std::vector<Expression> x;
        root.clear();
        for (int i = 0; i < variables; ++i)
        {
            x.push_back(Expression::variable(s.addVariable("x" + std::to_string(i), {-2, 2})));
            root.push_back(1.5 * u(rng));
        }
        for (int e = 0; e < equations; ++e)
        {
            Expression f;
            for (int i = 0; i < variables; ++i)
            {
                f += u(rng) * x[static_cast<std::size_t>(i)];
                for (int j = i; j < variables; ++j)
                    f += u(rng) * x[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(j)];
            }
            const double value = f.evaluate(root.data());
            s.addEquation(f - value);
        }
        return s;
    }

    System circle()
    {
        System s;
        const Expression x = Expression::variable(s.addVariable("x", {-2, 2}));
        const Expression y = Expression::variable(s.addVariable("y", {-2, 2}));
        s.addEquation(x * x + y * y - 1.0);
        return s;
    }

    System model(const std::string &name)
    {
        return singularis::mechanisms::loadMechanismFile(std::string(SINGULARIS_MODELS_DIR) + "/" + name + ".yaml")
            .formulation->system();
    }
}

TEST(BranchAndPrune, GeronoLemniscateIsCoveredByBoxesOfSizeSigma)
{
    // Sect. 3.3 (Fig. 3.4): y⁴ = y² − x², parametrised by (sin t cos t, sin t).
    System s;
    const Expression x = Expression::variable(s.addVariable("x", {-1.5, 1.5}));
    const Expression y = Expression::variable(s.addVariable("y", {-1.5, 1.5}));
    s.addEquation(pow(y, 4) - (y * y - x * x), "Gerono");
    BranchAndPruneOptions options;
    options.sigma = 0.05;
    const BoxSet set = branchAndPrune(s, options);
    ASSERT_TRUE(set.stats.complete);
    EXPECT_EQ(set.variables, (std::vector<std::string>{"x", "y"}));
    EXPECT_GT(set.boxes.size(), 40U);
    EXPECT_EQ(static_cast<long>(set.boxes.size()), set.stats.solutionBoxes);
    EXPECT_GT(set.stats.lpsSolved, 0);
    expectAllBoxesSmall(set, options.sigma);
    for (int k = 0; k < 500; ++k)
    {
        const double t = 2.0 * kPi * k / 500.0;
        EXPECT_TRUE(covered(set, {std::sin(t) * std::cos(t), std::sin(t)})) << "t = " << t;
    }
    // Every box lies within its diagonal of the curve (distance to a dense sampling).
    for (const auto &b : set.boxes)
    {
        const std::vector<double> c = centre(b.box);
        double best = 1e9;
        for (int k = 0; k < 20000; ++k)
        {
            const double t = 2.0 * kPi * k / 20000.0;
            best = std::min(best, std::hypot(c[0] - std::sin(t) * std::cos(t), c[1] - std::sin(t)));
        }
        EXPECT_LE(best, diagonal(b.box) + 1e-3);
    }
}

TEST(BranchAndPrune, SphereEquatorIsCoveredByBoxesOfSizeSigma)
{
    System s;
    const Expression x = Expression::variable(s.addVariable("x", {-2, 2}));
    const Expression y = Expression::variable(s.addVariable("y", {-2, 2}));
    const Expression z = Expression::variable(s.addVariable("z", {-2, 2}));
    s.addEquation(x * x + y * y + z * z - 1.0, "sphere");
    s.addEquation(z, "equator");
    BranchAndPruneOptions options;
    options.sigma = 0.05;
    const BoxSet set = branchAndPrune(s, options);
    ASSERT_TRUE(set.stats.complete);
    expectAllBoxesSmall(set, options.sigma);
    for (int k = 0; k < 500; ++k)
    {
        const double t = 2.0 * kPi * k / 500.0;
        EXPECT_TRUE(covered(set, {std::cos(t), std::sin(t), 0.0}));
    }
    for (const auto &b : set.boxes)
    {
        const std::vector<double> c = centre(b.box);
        const double distance = std::hypot(std::hypot(c[0], c[1]) - 1.0, c[2]);
        EXPECT_LE(distance, diagonal(b.box));
        // Newton from the centre lands within the diagonal as well.
        Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(c.data(), 3);
        ASSERT_TRUE(newtonSolve(s, q).converged);
        EXPECT_LE((q - Eigen::Map<const Eigen::VectorXd>(c.data(), 3)).norm(), diagonal(b.box));
    }
}

TEST(BranchAndPrune, ThreeSliderWithEqualLengthsHasSixForwardSingularities)
{
    // Sect. 2.4, L1 = L2 = 1: (±1, ±1, 0) and (0, 0, ±1).
    BranchAndPruneOptions options;
    options.sigma = 0.01;
    const BoxSet set = branchAndPrune(threeSliderForward(1.0, 1.0), options);
    ASSERT_TRUE(set.stats.complete);
    expectAllBoxesSmall(set, options.sigma);
    expectClustersAt(set, {{1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}, {0, 0, 1}, {0, 0, -1}});
    // The four regular configurations (with λ = (0, ±1)) are enclosed and certified.
    for (double a : {-1.0, 1.0})
        for (double b : {-1.0, 1.0})
            for (double l : {-1.0, 1.0})
            {
                const std::vector<double> p{a, b, 0.0, 0.0, l};
                EXPECT_TRUE(covered(set, p, 0.0));
                bool certified = false;
                for (const auto &box : set.boxes)
                    certified = certified || (box.certified && contains(box.box, p, 0.0));
                EXPECT_TRUE(certified);
            }
}

TEST(BranchAndPrune, ThreeSliderWithUnequalLengthsHasEightForwardSingularities)
{
    // L1 = 1, L2 = 0.8: (±1, ±0.8, 0) and (±0.6, 0, ±0.8).
    BranchAndPruneOptions options;
    options.sigma = 0.01;
    const BoxSet set = branchAndPrune(threeSliderForward(1.0, 0.8), options);
    ASSERT_TRUE(set.stats.complete);
    std::vector<std::vector<double>> expected;
    for (double a : {-1.0, 1.0})
        for (double b : {-1.0, 1.0})
        {
            expected.push_back({a, 0.8 * b, 0.0});
            expected.push_back({0.6 * a, 0.0, 0.8 * b});
        }
    expectClustersAt(set, expected);
}

TEST(BranchAndPrune, NeverLosesAPlantedRoot)
{
    std::mt19937 rng(314159);
    for (int trial = 0; trial < 6; ++trial)
    {
        std::vector<double> root;
        const bool square = trial < 4;
        const System s = plantedQuadratic(rng, 3, square ? 3 : 2, root);
        BranchAndPruneOptions options;
        options.sigma = square ? 1e-4 : 0.1;
        const BoxSet set = branchAndPrune(s, options);
        ASSERT_TRUE(set.stats.complete);
        EXPECT_TRUE(covered(set, root, 0.0)) << "trial " << trial;
    }
}

TEST(BranchAndPrune, FailingLinearProgramsKeepTheBox)
{
    // An iteration limit of 0 stops every LP before optimality: no bound may move because of
    // it, and the roots are still enclosed (by HC4 and bisection).
    std::mt19937 rng(2718);
    std::vector<double> root;
    const System s = plantedQuadratic(rng, 3, 3, root);
    BranchAndPruneOptions options;
    options.sigma = 1e-2;
    options.lpIterationLimit = 0;
    const BoxSet set = branchAndPrune(s, options);
    ASSERT_TRUE(set.stats.complete);
    EXPECT_GT(set.stats.lpsFailed, 0);
    EXPECT_TRUE(covered(set, root, 0.0));
}

TEST(BranchAndPrune, SolutionSetIsIdenticalForOneAndTwoThreads)
{
    for (const System &s : {model("four-bar"), threeSliderForward(1.0, 0.8)})
    {
        BranchAndPruneOptions options;
        options.sigma = 0.1;
        const BoxSet one = branchAndPrune(s, options);
        options.threads = 2;
        const BoxSet two = branchAndPrune(s, options);
        ASSERT_GT(one.boxes.size(), 0U);
        ASSERT_EQ(one.boxes.size(), two.boxes.size());
        EXPECT_EQ(one.stats.boxesProcessed, two.stats.boxesProcessed);
        for (std::size_t i = 0; i < one.boxes.size(); ++i)
        {
            EXPECT_EQ(one.boxes[i].certified, two.boxes[i].certified);
            for (std::size_t d = 0; d < one.boxes[i].box.size(); ++d)
            {
                EXPECT_EQ(one.boxes[i].box[d].lo, two.boxes[i].box[d].lo);
                EXPECT_EQ(one.boxes[i].box[d].hi, two.boxes[i].box[d].hi);
            }
        }
    }
}

TEST(BranchAndPrune, BoxLimitStopsEarlyAndKeepsTheBoxesFound)
{
    BranchAndPruneOptions options;
    options.sigma = 0.02;
    const BoxSet full = branchAndPrune(circle(), options);
    ASSERT_TRUE(full.stats.complete);
    options.maxBoxes = full.stats.boxesProcessed / 2;
    const BoxSet part = branchAndPrune(circle(), options);
    EXPECT_FALSE(part.stats.complete);
    EXPECT_GT(part.stats.pendingBoxes, 0);
    EXPECT_LE(part.stats.boxesProcessed, options.maxBoxes);
    ASSERT_GT(part.boxes.size(), 0U);
    EXPECT_LT(part.boxes.size(), full.boxes.size());
    // Same tree: every box found before the stop is a box of the complete run.
    for (const auto &b : part.boxes)
    {
        bool found = false;
        for (const auto &f : full.boxes)
            found = found || (f.box[0].lo == b.box[0].lo && f.box[0].hi == b.box[0].hi &&
                              f.box[1].lo == b.box[1].lo && f.box[1].hi == b.box[1].hi);
        EXPECT_TRUE(found);
    }
}

TEST(BranchAndPrune, TimeLimitAndInterruptStopTheSearch)
{
    const System fiveBar = model("five-bar");
    BranchAndPruneOptions options;
    options.sigma = 0.01;  // far more work than the limits allow
    options.timeLimit = 0.3;
    const auto start = std::chrono::steady_clock::now();
    const BoxSet limited = branchAndPrune(fiveBar, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_FALSE(limited.stats.complete);
    EXPECT_LT(seconds, 1.5);
    EXPECT_GE(limited.stats.timeSeconds, 0.3);

    std::atomic<bool> interrupt{false};
    int calls = 0;
    options.timeLimit = std::numeric_limits<double>::infinity();
    options.threads = 2;
    options.interrupt = &interrupt;
    options.progressInterval = 0.02;
    const std::thread::id caller = std::this_thread::get_id();
    options.progress = [&](const SolverStats &stats, long pending)
    {
        EXPECT_EQ(std::this_thread::get_id(), caller);  // the supervisor is the calling thread
        ++calls;
        EXPECT_GE(pending, 0);
        EXPECT_GE(stats.boxesProcessed, 0);
        interrupt = true;
    };
    const BoxSet interrupted = branchAndPrune(fiveBar, options);
    EXPECT_FALSE(interrupted.stats.complete);
    EXPECT_GE(calls, 1);
    EXPECT_LT(interrupted.stats.timeSeconds, 1.0);
}

TEST(BranchAndPrune, IsolatedRootsOfASquareSystemAreCertified)
{
    // x² + y² = 1, y = x²: x = ±√((√5 − 1)/2), y = (√5 − 1)/2.
    System s;
    const Expression x = Expression::variable(s.addVariable("x", {-2, 2}));
    const Expression y = Expression::variable(s.addVariable("y", {-2, 2}));
    s.addEquation(x * x + y * y - 1.0);
    s.addEquation(y - x * x);
    BranchAndPruneOptions options;
    options.sigma = 1e-8;
    const BoxSet set = branchAndPrune(s, options);
    ASSERT_TRUE(set.stats.complete);
    const double y0 = (std::sqrt(5.0) - 1.0) / 2.0;
    const std::vector<std::vector<double>> roots{{-std::sqrt(y0), y0}, {std::sqrt(y0), y0}};
    EXPECT_EQ(clusters(set, {0, 1}).size(), 2U);
    for (const auto &root : roots)
    {
        bool certified = false;
        for (const auto &b : set.boxes)
            certified = certified || (b.certified && contains(b.box, root, 1e-12));
        EXPECT_TRUE(certified);
    }
    for (const auto &b : set.boxes)
    {
        if (b.certified)
        {
            EXPECT_TRUE(contains(b.box, roots[0], 1e-12) || contains(b.box, roots[1], 1e-12));
        }
    }
}

TEST(BranchAndPrune, NonPolynomialEquationsAreSolvedByTheIntervalContractor)
{
    // sin x = 1/2 on [−4, 4]: π/6, 5π/6, −7π/6.
    {
        System s;
        const Expression x = Expression::variable(s.addVariable("x", {-4, 4}));
        s.addEquation(sin(x) - 0.5);
        BranchAndPruneOptions options;
        options.sigma = 1e-6;
        const BoxSet set = branchAndPrune(s, options);
        ASSERT_TRUE(set.stats.complete);
        EXPECT_EQ(clusters(set, {0}).size(), 3U);
        for (double root : {kPi / 6.0, 5.0 * kPi / 6.0, -7.0 * kPi / 6.0})
            EXPECT_TRUE(covered(set, {root}, 1e-12)) << root;
    }
    // x / y = 2, √y = 1/2: (1/2, 1/4).
    {
        System s;
        const Expression x = Expression::variable(s.addVariable("x", {-3, 3}));
        const Expression y = Expression::variable(s.addVariable("y", {0.1, 3}));
        s.addEquation(x / y - 2.0);
        s.addEquation(sqrt(y) - 0.5);
        BranchAndPruneOptions options;
        options.sigma = 1e-6;
        const BoxSet set = branchAndPrune(s, options);
        ASSERT_TRUE(set.stats.complete);
        ASSERT_GE(set.boxes.size(), 1U);
        EXPECT_TRUE(covered(set, {0.5, 0.25}, 1e-12));
        for (const auto &b : set.boxes)
            EXPECT_TRUE(contains(b.box, {0.5, 0.25}, 1e-5));
    }
}

TEST(BranchAndPrune, InequalitiesCutTheSolutionSet)
{
    // The unit circle with x ≥ 0.5: an arc from −60° to 60°.
    System s = circle();
    s.addInequality(Expression::variable(0) - 0.5);
    BranchAndPruneOptions options;
    options.sigma = 0.02;
    const BoxSet set = branchAndPrune(s, options);
    ASSERT_TRUE(set.stats.complete);
    for (const auto &b : set.boxes)
        EXPECT_GE(b.box[0].hi, 0.5);
    for (int k = -50; k <= 50; ++k)
    {
        const double t = kPi / 3.0 * k / 50.0;
        EXPECT_TRUE(covered(set, {std::cos(t), std::sin(t)}));
    }
}

TEST(BranchAndPrune, SmearBisectionAndHC4AloneStillCoverTheSet)
{
    System s;
    const Expression x = Expression::variable(s.addVariable("x", {-2, 2}));
    const Expression y = Expression::variable(s.addVariable("y", {-3, 3}));
    s.addEquation(x * x + 0.25 * y * y - 1.0, "ellipse");
    for (int variant = 0; variant < 2; ++variant)
    {
        BranchAndPruneOptions options;
        options.sigma = 0.05;
        options.smear = variant == 0;
        options.linearRelaxation = variant == 0;
        const BoxSet set = branchAndPrune(s, options);
        ASSERT_TRUE(set.stats.complete);
        expectAllBoxesSmall(set, options.sigma);
        EXPECT_EQ(set.stats.lpsSolved > 0, options.linearRelaxation);
        for (int k = 0; k < 300; ++k)
        {
            const double t = 2.0 * kPi * k / 300.0;
            EXPECT_TRUE(covered(set, {std::cos(t), 2.0 * std::sin(t)})) << "variant " << variant;
        }
    }
}

TEST(BranchAndPrune, DoubleButterflyWithFixedInputsEnclosesItsSeedAssembly)
{
    // Sect. 4.5.1 in angle form (sin/cos through HC4 and auxiliaries): with the three inputs
    // fixed at the seed, the seed assembly (refined by Newton) lies in a certified box, and
    // every certified box holds a point where Φ vanishes.
    const auto file =
        singularis::mechanisms::loadMechanismFile(std::string(SINGULARIS_MODELS_DIR) + "/double-butterfly.yaml");
    System s = file.formulation->system();
    Eigen::VectorXd q(static_cast<Eigen::Index>(s.numVariables()));
    for (std::size_t i = 0; i < s.numVariables(); ++i)
        q[static_cast<Eigen::Index>(i)] = file.seed.at(s.variable(static_cast<int>(i)).name);
    for (const char *input : {"l5", "l7", "th7"})
        s.addEquation(Expression::variable(s.variableIndex(input)) - file.seed.at(input), "fix input");
    ASSERT_TRUE(newtonSolve(s, q).converged);
    BranchAndPruneOptions options;
    options.sigma = 0.01;
    const BoxSet set = branchAndPrune(s, options);
    ASSERT_TRUE(set.stats.complete);
    const std::vector<double> seed(q.data(), q.data() + q.size());
    bool found = false;
    for (const auto &b : set.boxes)
    {
        found = found || (b.certified && contains(b.box, seed, 1e-9));
        if (!b.certified)
            continue;
        const std::vector<double> middle = centre(b.box);
        Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(middle.data(), q.size());
        ASSERT_TRUE(newtonSolve(s, c).converged);
        EXPECT_LT(s.residual(c), 1e-10);
    }
    EXPECT_TRUE(found);
}
