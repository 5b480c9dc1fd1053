// The chart domain P_i of Sect. 5.3 (vertex enumeration as in the CuikSuite).
#include <functional>
#include <set>
#include <random>

#include <Eigen/LU>

#include <gtest/gtest.h>

#include "singularis/planners/Polytope.h"

using singularis::planners::Polytope;

namespace
{
    /** Brute-force check: every vertex satisfies every constraint and lies on at least n of them. */
    void expectConsistent(const Polytope &p, const std::vector<std::pair<Eigen::VectorXd, double>> &cuts, double h)
    {
        const int n = p.dimension();
        for (std::size_t i = 0; i < p.vertexCount(); ++i)
        {
            const Eigen::VectorXd &v = p.vertex(i);
            int tight = 0;
            for (int k = 0; k < n; ++k)
            {
                EXPECT_LE(std::abs(v[k]), h + 1e-9);
                tight += std::abs(std::abs(v[k]) - h) < 1e-9;
            }
            for (const auto &[a, b] : cuts)
            {
                EXPECT_LE(a.dot(v), b + 1e-9);
                tight += std::abs(a.dot(v) - b) < 1e-9;
            }
            EXPECT_GE(tight, n) << "vertex " << i << " is not a vertex";
        }
    }

    /** Every point where n of the constraints a·s ≤ β (independent ones) are tight and all hold. */
    std::vector<Eigen::VectorXd> bruteForceVertices(const std::vector<std::pair<Eigen::VectorXd, double>> &all, int n)
    {
        std::vector<Eigen::VectorXd> brute;
        std::vector<int> pick(n);
        std::function<void(int, int)> choose = [&](int depth, int from) {
            if (depth == n)
            {
                Eigen::MatrixXd A(n, n);
                Eigen::VectorXd b(n);
                for (int i = 0; i < n; ++i)
                {
                    A.row(i) = all[pick[i]].first.transpose();
                    b[i] = all[pick[i]].second;
                }
                const Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
                if (lu.rank() < n)
                    return;
                const Eigen::VectorXd v = lu.solve(b);
                for (const auto &[a, beta] : all)
                    if (a.dot(v) > beta + 1e-9)
                        return;
                for (const auto &w : brute)
                    if ((w - v).norm() < 1e-9)
                        return;
                brute.push_back(v);
                return;
            }
            for (int i = from; i < static_cast<int>(all.size()); ++i)
            {
                pick[depth] = i;
                choose(depth + 1, i + 1);
            }
        };
        choose(0, 0);
        return brute;
    }
}

TEST(Polytope, CubeHasTwoToTheNVerticesAndNTwoToTheNMinusOneEdges)
{
    for (int n = 1; n <= 6; ++n)
    {
        const Polytope p(n, 1.0);
        EXPECT_EQ(p.vertexCount(), static_cast<std::size_t>(1 << n));
        EXPECT_EQ(p.edges().size(), static_cast<std::size_t>(n * (1 << (n - 1))));
        EXPECT_EQ(p.exteriorVertex(1.0), 0);  // corners at sqrt(n): outside B for n > 1; uncut ends for n = 1
    }
}

TEST(Polytope, SquareCutByADiagonalHalfPlaneIsAPentagon)
{
    Polytope p(2, 1.0);
    const Eigen::Vector2d a(1.0, 1.0);
    EXPECT_TRUE(p.cut(a, 1.0));
    EXPECT_EQ(p.vertexCount(), 5u);  // (1,1) replaced by (1,0) and (0,1)
    EXPECT_EQ(p.edges().size(), 5u);
    expectConsistent(p, {{a, 1.0}}, 1.0);
    EXPECT_TRUE(p.contains(Eigen::Vector2d(0.4, 0.4)));
    EXPECT_FALSE(p.contains(Eigen::Vector2d(0.6, 0.6)));
    EXPECT_FALSE(p.cut(a, 1.5));  // redundant: nothing cut off
}

TEST(Polytope, RandomCutsGiveExactlyTheVerticesOfBruteForceEnumeration)
{
    // Brute force: every n of the constraints (cube faces and cuts), solved, kept if feasible.
    std::mt19937 rng(3);
    std::normal_distribution<double> g(0.0, 1.0);
    // n ≥ 4: cuts that put more than 16 vertices on their hyperplane, whose edges are found by
    // hashing the vertices' face subsets; the later cuts need those edges to find their vertices.
    for (int n = 2; n <= 6; ++n)
    {
        const int cutCount = n <= 3 ? 7 * n : 24 - 2 * n;
        Polytope p(n, 1.0);
        std::vector<std::pair<Eigen::VectorXd, double>> cuts, all;
        for (int i = 0; i < n; ++i)
            for (const double sign : {1.0, -1.0})
                all.emplace_back(sign * Eigen::VectorXd::Unit(n, i), 1.0);
        for (int k = 0; k < cutCount; ++k)
        {
            Eigen::VectorXd c(n);
            for (int i = 0; i < n; ++i)
                c[i] = g(rng);
            c *= 1.5 / c.norm();  // neighbours at distance 1.5 r: s·c = ‖c‖²/2
            cuts.emplace_back(c, 0.5 * c.squaredNorm());
            all.push_back(cuts.back());
            p.cut(c, 0.5 * c.squaredNorm());
        }
        expectConsistent(p, cuts, 1.0);
        const std::vector<Eigen::VectorXd> brute = bruteForceVertices(all, n);
        EXPECT_EQ(p.vertexCount(), brute.size()) << "n = " << n;
        for (const auto &v : brute)
        {
            bool found = false;
            for (std::size_t i = 0; i < p.vertexCount(); ++i)
                found = found || (p.vertex(i) - v).norm() < 1e-9;
            EXPECT_TRUE(found) << "n = " << n << ": missing vertex " << v.transpose();
        }
        // A simple polytope: every vertex has n edges, along which n − 1 constraints stay tight.
        std::vector<int> degree(p.vertexCount(), 0);
        for (const auto &[u, w] : p.edges())
        {
            ++degree[static_cast<std::size_t>(u)];
            ++degree[static_cast<std::size_t>(w)];
            int common = 0;
            for (const auto &[a, beta] : all)
                common += std::abs(a.dot(p.vertex(u)) - beta) < 1e-9 && std::abs(a.dot(p.vertex(w)) - beta) < 1e-9;
            EXPECT_EQ(common, n - 1) << "n = " << n << ": edge " << u << "-" << w;
        }
        for (std::size_t i = 0; i < degree.size(); ++i)
            EXPECT_EQ(degree[i], n) << "n = " << n << ": vertex " << i;
    }
}

TEST(Polytope, ManyNeighboursAllAroundCloseTheChart)  // Fig. 5.4c
{
    std::mt19937 rng(5);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int n = 2; n <= 4; ++n)
    {
        Polytope p(n, 1.0);
        for (int k = 0; k < 80 * n; ++k)
        {
            Eigen::VectorXd c(n);
            for (int i = 0; i < n; ++i)
                c[i] = g(rng);
            c *= 1.2 / c.norm();
            p.cut(c, 0.5 * c.squaredNorm());
        }
        EXPECT_EQ(p.exteriorVertex(1.0), -1) << "n = " << n;
        EXPECT_TRUE(p.contains(Eigen::VectorXd::Zero(n)));
    }
}

TEST(Polytope, BlockedVerticesNoLongerKeepTheChartOpen)
{
    Polytope p(2, 1.0);
    for (int i = 0; i < 4; ++i)
    {
        const int v = p.exteriorVertex(1.0);
        ASSERT_GE(v, 0);
        p.block(static_cast<std::size_t>(v));
    }
    EXPECT_EQ(p.exteriorVertex(1.0), -1);
}

TEST(Polytope, TheEndsOfAOneDimensionalDomainAreOpenUntilCut)
{
    // For n = 1 the cube [−r, r] is the ball B_i: its ends lie on the sphere, yet a 1-D chart
    // must still be expanded from them, and closes once a neighbour on each side has cut them.
    Polytope p(1, 1.0);
    const int first = p.exteriorVertex(1.0);
    ASSERT_GE(first, 0);
    EXPECT_DOUBLE_EQ(std::abs(p.vertex(static_cast<std::size_t>(first))[0]), 1.0);
    const double side = p.vertex(static_cast<std::size_t>(first))[0];
    // A neighbour at distance 0.9 on that side: the hyperplane s·c = ‖c‖²/2 cuts at 0.45.
    ASSERT_TRUE(p.cut(Eigen::VectorXd::Constant(1, 0.9 * side), 0.5 * 0.81));
    const int second = p.exteriorVertex(1.0);
    ASSERT_GE(second, 0);
    EXPECT_DOUBLE_EQ(p.vertex(static_cast<std::size_t>(second))[0], -side);
    ASSERT_TRUE(p.cut(Eigen::VectorXd::Constant(1, -0.9 * side), 0.5 * 0.81));
    EXPECT_EQ(p.exteriorVertex(1.0), -1);
}

namespace
{
    /** p's vertices are those of brute force on `all` (the cube's faces and the cuts), and its
        edges join two vertices whose common tight constraints meet in a line, none twice. */
    void expectExactly(const Polytope &p, const std::vector<std::pair<Eigen::VectorXd, double>> &all)
    {
        const int n = p.dimension();
        const std::vector<Eigen::VectorXd> brute = bruteForceVertices(all, n);
        EXPECT_EQ(p.vertexCount(), brute.size());
        for (const auto &v : brute)
        {
            bool found = false;
            for (std::size_t i = 0; i < p.vertexCount(); ++i)
                found = found || (p.vertex(i) - v).norm() < 1e-9;
            EXPECT_TRUE(found) << "missing vertex " << v.transpose();
        }
        std::set<std::pair<int, int>> seen;
        for (const auto &[u, w] : p.edges())
        {
            EXPECT_TRUE(seen.insert({std::min(u, w), std::max(u, w)}).second) << "edge " << u << "-" << w << " twice";
            // The constraints tight at both ends meet in a line, not in a larger face.
            Eigen::MatrixXd tight(0, n);
            for (const auto &[a, beta] : all)
                if (std::abs(a.dot(p.vertex(u)) - beta) < 1e-9 && std::abs(a.dot(p.vertex(w)) - beta) < 1e-9)
                {
                    tight.conservativeResize(tight.rows() + 1, n);
                    tight.row(tight.rows() - 1) = a.transpose();
                }
            EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(tight).rank(), n - 1) << "edge " << u << "-" << w;
        }
    }

    /** The cube's faces, as constraints a·s ≤ 1. */
    std::vector<std::pair<Eigen::VectorXd, double>> cubeFaces(int n)
    {
        std::vector<std::pair<Eigen::VectorXd, double>> all;
        for (int i = 0; i < n; ++i)
            for (const double sign : {1.0, -1.0})
                all.emplace_back(sign * Eigen::VectorXd::Unit(n, i), 1.0);
        return all;
    }

    /** Cuts p in turn, checking after each cut its vertices and edges (expectExactly) and that
        the vertex at `kept`, blocked before the cuts, is the only blocked one. */
    void expectCutsThroughVertices(Polytope p, const Eigen::VectorXd &kept,
                                   const std::vector<std::pair<Eigen::VectorXd, double>> &cuts)
    {
        std::vector<std::pair<Eigen::VectorXd, double>> all = cubeFaces(p.dimension());
        std::size_t corner = p.vertexCount();
        for (std::size_t i = 0; i < p.vertexCount(); ++i)
            if ((p.vertex(i) - kept).norm() < 1e-12)
                corner = i;
        ASSERT_LT(corner, p.vertexCount());
        p.block(corner);
        for (const auto &[a, beta] : cuts)
        {
            EXPECT_TRUE(p.cut(a, beta));
            all.emplace_back(a, beta);
            expectExactly(p, all);
            std::size_t blocked = 0;
            for (std::size_t i = 0; i < p.vertexCount(); ++i)
                if (p.blocked(i))
                {
                    ++blocked;
                    EXPECT_LT((p.vertex(i) - kept).norm(), 1e-12);
                }
            EXPECT_EQ(blocked, 1u);
        }
    }
}

TEST(Polytope, CutsThroughVerticesKeepThemWithTheirExtraFaceAndTheirBlock)
{
    // x + y + z ≤ 1 cuts off (1, 1, 1), the last vertex, and passes through its three
    // neighbours, which then lie on four faces; x ≤ 0.5 crosses edges between such vertices and
    // renumbers the blocked (−1, −1, 1). It leaves the four vertices with x = −1 and the five of
    // the section x = 0.5, the square |y|, |z| ≤ 1 cut by y + z ≤ 0.5.
    expectCutsThroughVertices(Polytope(3, 1.0), Eigen::Vector3d(-1.0, -1.0, 1.0),
                              {{Eigen::Vector3d(1.0, 1.0, 1.0), 1.0}, {Eigen::Vector3d(1.0, 0.0, 0.0), 0.5}});
    // −x − y ≤ 0 cuts off (−1, −1), the first vertex, and passes through the next two; x ≤ 0.5
    // then crosses the diagonal edge between them. The blocked (−1, 1) is renumbered by both.
    expectCutsThroughVertices(Polytope(2, 1.0), Eigen::Vector2d(-1.0, 1.0),
                              {{Eigen::Vector2d(-1.0, -1.0), 0.0}, {Eigen::Vector2d(1.0, 0.0), 0.5}});
    // 2y + z ≤ 1 passes through the four vertices of the square y = 1, z = −1, which then share
    // three faces with each other, also across the square's diagonals; those are no edges, and a
    // second cut that crosses one must not put a vertex on it.
    expectCutsThroughVertices(Polytope(4, 1.0), -Eigen::Vector4d::Ones(),
                              {{Eigen::Vector4d(0.0, 2.0, 1.0, 0.0), 1.0}, {Eigen::Vector4d(1.23161, -0.366617, -0.488169, 0.265364), 0.98}});
    // In 6-D, x1 + ... + x6 ≤ 0 passes through the 20 vertices with three coordinates +1, more
    // than are paired directly: their edges on the new face are found by hashing the subsets of
    // their seven faces. x1 ≤ 0.5 then crosses edges between such vertices.
    expectCutsThroughVertices(Polytope(6, 1.0), -Eigen::VectorXd::Ones(6),
                              {{Eigen::VectorXd::Ones(6), 0.0}, {Eigen::VectorXd::Unit(6, 0), 0.5}});
}

TEST(Polytope, TakesMoreCutsThanEighteenBitFaceIdsCouldName)
{
    // Face sets were once packed 18 bits per face id, which capped a domain at 2^18 − 2 cuts;
    // their keys are now hashes, checked exactly. Each cut moves the upper end of [−1, 1] down
    // by 1e-6 and must cut it off.
    Polytope p(1, 1.0);
    const Eigen::VectorXd a = Eigen::VectorXd::Ones(1);
    const int cuts = (1 << 18) + 2;
    for (int k = 0; k < cuts; ++k)
        ASSERT_TRUE(p.cut(a, 1.0 - 1e-6 * (k + 1))) << "cut " << k;
    ASSERT_EQ(p.vertexCount(), 2u);
    const double upper = std::max(p.vertex(0)[0], p.vertex(1)[0]), lower = std::min(p.vertex(0)[0], p.vertex(1)[0]);
    EXPECT_NEAR(upper, 1.0 - 1e-6 * cuts, 1e-12);
    EXPECT_DOUBLE_EQ(lower, -1.0);
    EXPECT_EQ(p.edges().size(), 1u);
}

TEST(Polytope, RandomCutsThroughVerticesGiveExactlyTheVerticesOfBruteForceEnumeration)
{
    // Degenerate cuts as flat or symmetric atlases make them: small integer normals through a
    // vertex (the origin kept inside, as in every chart domain), mixed with generic cuts, and
    // vertices blocked on the way. A wrong edge shows at the next cut that crosses it.
    for (int seed = 0; seed < 12; ++seed)
        for (int n = 2; n <= 5; ++n)
        {
            std::mt19937 rng(static_cast<unsigned>(10 * seed + n));
            std::uniform_int_distribution<int> digit(-2, 2);
            std::normal_distribution<double> g(0.0, 1.0);
            Polytope p(n, 1.0);
            std::vector<std::pair<Eigen::VectorXd, double>> all = cubeFaces(n);
            for (int k = 0, tries = 0; k < (n <= 3 ? 10 : 6) && tries < 1000; ++tries)
            {
                Eigen::VectorXd c(n);
                double beta;
                if (k % 2 == 0)
                {
                    for (int i = 0; i < n; ++i)
                        c[i] = digit(rng);
                    beta = c.dot(p.vertex(rng() % p.vertexCount()));
                    if (c.isZero() || beta < 0.05 * c.norm())
                        continue;
                }
                else
                {
                    for (int i = 0; i < n; ++i)
                        c[i] = g(rng);
                    c *= 1.4 / c.norm();
                    beta = 0.5 * c.squaredNorm();
                }
                if (rng() % 4 == 0)
                    p.block(rng() % p.vertexCount());
                p.cut(c, beta);
                all.emplace_back(c, beta);
                expectExactly(p, all);
                ++k;
                if (::testing::Test::HasFailure())
                    FAIL() << "seed " << seed << ", n = " << n << ", cut " << k;
            }
        }
}
