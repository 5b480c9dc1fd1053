// Singularity sets solved by branch-and-prune (Algorithm 3.1) and read back as points: the book's
// 3-slider counts (Sect. 2.4), the 2-DOF mechanism (Sect. 3.5.3) and a 3-RRR slice (Sect. 3.5.1).
#include <cmath>
#include <map>
#include <queue>
#include <set>

#include <gtest/gtest.h>

#include "TestModels.h"
#include "singularis/mechanisms/Kinematics.h"
#include "singularis/mechanisms/SingularPoints.h"
#include "singularis/mechanisms/SingularitySystem.h"
#include "singularis/solver/BranchAndPrune.h"

using namespace singularis;
using S = mechanisms::SingularitySet;

namespace
{
    struct Solved
    {
        mechanisms::SingularitySystem system;
        solver::BoxSet boxes;
        mechanisms::SingularPoints points;
    };

    /** The same system over a smaller search box: `ranges` replaces the ranges of some variables. */
    solver::System narrowed(const solver::System &system, const std::map<std::string, solver::Interval> &ranges)
    {
        solver::System n;
        for (const auto &v : system.variables())
            n.addVariable(v.name, ranges.count(v.name) ? ranges.at(v.name) : v.range);
        for (const auto &e : system.equations())
            n.addEquation(e.function, e.label);
        for (const auto &g : system.inequalities())
            n.addInequality(g.function, g.label);
        return n;
    }

    Solved solve(const mechanisms::Formulation &f, S set, double sigma, const mechanisms::SingularitySystemOptions &o = {},
                 const std::map<std::string, solver::Interval> &ranges = {})
    {
        Solved s;
        s.system = mechanisms::buildSingularitySystem(f, set, o);
        s.system.system = narrowed(s.system.system, ranges);
        solver::BranchAndPruneOptions options;
        options.sigma = sigma;
        options.timeLimit = 60;
        s.boxes = solver::branchAndPrune(s.system.system, options);
        EXPECT_TRUE(s.boxes.stats.complete) << toString(set);
        s.points = mechanisms::singularPoints(f, s.system, s.boxes);
        return s;
    }

    /** The representative configurations, each required to have converged. */
    std::vector<mechanisms::SingularPoint> representatives(const Solved &s)
    {
        std::vector<mechanisms::SingularPoint> r;
        for (const auto &p : s.points.points)
            if (p.representative)
            {
                EXPECT_TRUE(p.converged) << p.q.transpose();
                r.push_back(p);
            }
        return r;
    }

    /** Sorted rounded q of the points, to compare sets of configurations. */
    std::vector<std::vector<double>> configurations(const std::vector<mechanisms::SingularPoint> &points)
    {
        std::vector<std::vector<double>> c;
        for (const auto &p : points)
        {
            std::vector<double> q;
            for (Eigen::Index i = 0; i < p.q.size(); ++i)
                q.push_back(std::round(p.q[i] * 1e6) / 1e6 + 0.0);
            c.push_back(q);
        }
        std::sort(c.begin(), c.end());
        return c;
    }

    std::vector<std::vector<double>> expected(std::vector<std::vector<double>> c)
    {
        std::sort(c.begin(), c.end());
        return c;
    }
}

TEST(ThreeSliderSets, EqualLengthsHaveSixSingularConfigurations)
{
    // Sect. 2.4, L1 = L2 = 1: six isolated configurations, all forward and inverse;
    // (±1, ±1, 0) are IO, II, RPM and (0, 0, ±1) RI, RO, IIM.
    const auto file = test::loadModel("three-slider");
    const auto &f = *file.formulation;
    const std::vector<std::vector<double>> all = expected(
        {{1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}, {0, 0, 1}, {0, 0, -1}});
    for (const S set : {S::Forward, S::Inverse})
    {
        const Solved s = solve(f, set, 0.01);
        const auto points = representatives(s);
        ASSERT_EQ(s.points.clusters.size(), 6u) << toString(set);
        EXPECT_EQ(configurations(points), all) << toString(set);
        for (const auto &p : points)
        {
            const bool onXAxis = std::abs(p.q[2]) > 0.5;
            EXPECT_EQ(p.types, onXAxis ? (std::vector<S>{S::Forward, S::Inverse, S::RI, S::RO, S::IIM})
                                       : (std::vector<S>{S::Forward, S::Inverse, S::II, S::IO, S::RPM}))
                << p.q.transpose();
        }
    }
    // Solving the lower-level systems gives the same split.
    const std::vector<std::vector<double>> xc0 = expected({{1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}});
    const std::vector<std::vector<double>> xaxis = expected({{0, 0, 1}, {0, 0, -1}});
    for (const S set : {S::IO, S::II, S::RPM})
        EXPECT_EQ(configurations(representatives(solve(f, set, 0.01))), xc0) << toString(set);
    for (const S set : {S::RI, S::RO, S::IIM})
        EXPECT_EQ(configurations(representatives(solve(f, set, 0.01))), xaxis) << toString(set);
}

TEST(ThreeSliderSets, UnequalLengthsHaveEightForwardSingularitiesAndNoRINorIIM)
{
    // Sect. 2.4, L1 = 1, L2 = 0.8: (±1, ±0.8, 0) IO, II, RPM; (±0.6, 0, ±0.8) RO, II, forward only.
    const auto file = test::loadModel("three-slider-unequal");
    const auto &f = *file.formulation;
    const std::vector<std::vector<double>> xc0 = expected({{1, 0.8, 0}, {1, -0.8, 0}, {-1, 0.8, 0}, {-1, -0.8, 0}});
    const std::vector<std::vector<double>> yb0 = expected({{0.6, 0, 0.8}, {0.6, 0, -0.8}, {-0.6, 0, 0.8}, {-0.6, 0, -0.8}});
    std::vector<std::vector<double>> both = xc0;
    both.insert(both.end(), yb0.begin(), yb0.end());
    std::sort(both.begin(), both.end());

    const Solved forward = solve(f, S::Forward, 0.01);
    EXPECT_EQ(configurations(representatives(forward)), both);
    for (const auto &p : representatives(forward))
        EXPECT_EQ(p.types, std::abs(p.q[2]) < 0.1 ? (std::vector<S>{S::Forward, S::Inverse, S::II, S::IO, S::RPM})
                                                  : (std::vector<S>{S::Forward, S::RO, S::II}))
            << p.q.transpose();
    EXPECT_EQ(configurations(representatives(solve(f, S::Inverse, 0.01))), xc0);
    for (const S set : {S::IO, S::RPM})
        EXPECT_EQ(configurations(representatives(solve(f, set, 0.01))), xc0) << toString(set);
    EXPECT_EQ(configurations(representatives(solve(f, S::RO, 0.01))), yb0);
    EXPECT_EQ(configurations(representatives(solve(f, S::II, 0.01))), both);
    for (const S set : {S::RI, S::IIM})
        EXPECT_TRUE(solve(f, set, 0.01).boxes.boxes.empty()) << toString(set);
}

TEST(TwoDofSets, TheRPMConfigurationsWithPositiveThetaAAreIIAndIOButNotRIRONorIIM)
{
    // Sect. 3.5.3: 8 RPM configurations, θA = ±60°, θB = θD = ±120°, θC ∈ {θD, θD + 180°}, two
    // dyad positions each; they are II and IO but not RI or RO, and there is no IIM point. The
    // whole search takes about a minute with the current solver (bench_singularities runs it):
    // here the box is cut to θA ∈ [0.9, 1.2], which holds the four with θA = +60°.
    const auto file = test::loadModel("two-dof");
    const auto &f = *file.formulation;
    const auto &sys = f.system();
    const std::map<std::string, solver::Interval> window = {{"thA", {0.9, 1.2}}};
    const Solved rpm = solve(f, S::RPM, 0.1, {}, window);
    const auto points = representatives(rpm);
    ASSERT_EQ(points.size(), 4u);
    for (const auto &p : points)
    {
        EXPECT_NEAR(p.q[sys.variableIndex("thA")], M_PI / 3, 1e-6);
        EXPECT_NEAR(p.q[sys.variableIndex("thD")], 2 * M_PI / 3, 1e-6);
        EXPECT_NEAR(p.q[sys.variableIndex("thB")], 2 * M_PI / 3, 1e-6);
        const double thC = p.q[sys.variableIndex("thC")];
        EXPECT_TRUE(std::abs(thC - 2 * M_PI / 3) < 1e-6 || std::abs(thC + M_PI / 3) < 1e-6) << thC;
        EXPECT_EQ(p.types, (std::vector<S>{S::Forward, S::Inverse, S::II, S::IO, S::RPM})) << p.q.transpose();
    }
    // Distinct configurations that project in coincident pairs on (x, y, θA):
    // (4/3, −4/√3) and (2/3, −2/√3).
    EXPECT_EQ(configurations(points).size(), 4u);
    std::set<std::pair<long, long>> projected;
    for (const auto &p : points)
        projected.insert({std::lround(p.q[sys.variableIndex("x")] * 1e4), std::lround(p.q[sys.variableIndex("y")] * 1e4)});
    EXPECT_EQ(projected, (std::set<std::pair<long, long>>{{13333, -23094}, {6667, -11547}}));
    EXPECT_TRUE(solve(f, S::IIM, 0.1, {}, window).boxes.boxes.empty());
}

TEST(ThreeRRRSets, ForwardSliceBoxesHoldSingularPointsAndCoverEverySignChange)
{
    // Forward singularities at the fixed platform angle θ8 = 0.3 (a curve of the slice, Sect. 3.5.1),
    // in the part of the slice swept by one assembly branch around the seed: C is sampled on a grid
    // of platform positions (x7, y7) by continuation from the seed, and the search box is the hull
    // of the samples (the whole slice takes minutes with the current solver: bench_singularities).
    auto file = test::loadModel("three-rrr");
    mechanisms::checkMobility(file);
    const auto &f = *file.formulation;
    const double theta = 0.3, h = 0.05;
    const int n = 2;
    auto onSlice = [&](double x, double y, Eigen::VectorXd &q) {
        solver::System target = f.system();
        for (const auto &e : f.fixingEquations({{"out.x", x}, {"out.y", y}, {"out.theta", theta}}))
            target.addEquation(e);
        const Eigen::VectorXd from = q;
        return solver::newtonSolve(target, q).converged && (q - from).norm() < 10 * h;
    };
    // Centre: from the seed's branch at θ8 = 0.3, 0.7 down in y7, where det L_y changes sign.
    Eigen::VectorXd q0 = mechanisms::solveConfiguration(f, {{"out.theta", theta}}, file.seed).q;
    const double x0 = f.coordinateValue(f.coordinateIndex("out.x"), q0);
    const double y0 = f.coordinateValue(f.coordinateIndex("out.y"), q0) - 0.7;
    for (int k = 1; k <= 28; ++k)
        ASSERT_TRUE(onSlice(x0, y0 + 0.7 - 0.025 * k, q0));
    std::map<std::pair<int, int>, Eigen::VectorXd> grid;
    std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> neighbours;
    std::queue<std::pair<int, int>> open;
    grid[{0, 0}] = q0;
    open.push({0, 0});
    while (!open.empty())
    {
        const auto [i, j] = open.front();
        open.pop();
        const Eigen::VectorXd q = grid[{i, j}];
        for (const auto &[di, dj] : {std::pair{1, 0}, {0, 1}, {-1, 0}, {0, -1}})
        {
            const std::pair<int, int> next{i + di, j + dj};
            if (std::abs(next.first) > n || std::abs(next.second) > n)
                continue;
            if (!grid.count(next))
            {
                Eigen::VectorXd qn = q;
                if (!onSlice(x0 + h * next.first, y0 + h * next.second, qn))
                    continue;  // out of this branch's reach
                grid[next] = qn;
                open.push(next);
            }
            if (di + dj > 0)  // each pair once
                neighbours.emplace_back(q, grid[next]);
        }
    }
    const int nq = static_cast<int>(f.system().numVariables());
    std::map<std::string, solver::Interval> hull;
    for (int v = 0; v < nq; ++v)
    {
        solver::Interval r{INFINITY, -INFINITY};
        for (const auto &[key, q] : grid)
            r = {std::min(r.lo, q[v] - 0.02), std::max(r.hi, q[v] + 0.02)};
        hull[f.system().variable(v).name] = {std::max(r.lo, f.system().variable(v).range.lo),
                                             std::min(r.hi, f.system().variable(v).range.hi)};
    }

    mechanisms::SingularitySystemOptions o;
    o.extraEquations = f.fixingEquations({{"out.theta", theta}});
    const Solved s = solve(f, S::Forward, 0.1, o, hull);
    ASSERT_FALSE(s.boxes.boxes.empty());

    // Every box gives a Newton point on the slice with L_y singular.
    mechanisms::SingularPointsOptions po;
    po.maxPoints = s.boxes.boxes.size() + s.points.clusters.size();
    const auto all = mechanisms::singularPoints(f, s.system, s.boxes, po);
    std::size_t converged = 0;
    for (const auto &p : all.points)
        if (p.converged)
        {
            ++converged;
            EXPECT_LT(std::abs(*p.detLy), 1e-8);
            EXPECT_NEAR(f.coordinateValue(f.coordinateIndex("out.theta"), p.q), theta, 1e-9);
        }
    EXPECT_EQ(converged, all.points.size());

    // Where det L_y changes sign between neighbouring samples, a returned box is near.
    int signChanges = 0;
    for (const auto &[q, qn] : neighbours)
    {
        if (mechanisms::analyseVelocity(f, q).detLy * mechanisms::analyseVelocity(f, qn).detLy >= 0)
            continue;
        ++signChanges;
        double best = INFINITY, diagonal = 0.0;
        for (const auto &b : s.boxes.boxes)
        {
            double d2 = 0.0, diag2 = 0.0;
            for (int i = 0; i < nq; ++i)
            {
                const double e = std::max({b.box[i].lo - q[i], q[i] - b.box[i].hi, 0.0});
                d2 += e * e;
                diag2 += b.box[i].width() * b.box[i].width();
            }
            if (std::sqrt(d2) < best)
            {
                best = std::sqrt(d2);
                diagonal = std::sqrt(diag2);
            }
        }
        EXPECT_LE(best, (qn - q).norm() + diagonal) << q.transpose();
    }
    EXPECT_GT(signChanges, 0);
}
