// Connected components of box sets, and the points refined from them.
#include <chrono>
#include <cmath>

#include <gtest/gtest.h>

#include "TestModels.h"
#include "singularis/mechanisms/BoxClustering.h"
#include "singularis/mechanisms/SingularPoints.h"

using namespace singularis;
using mechanisms::SingularitySet;

namespace
{
    solver::SolutionBox box(std::initializer_list<std::pair<double, double>> ranges)
    {
        solver::SolutionBox b;
        for (const auto &[lo, hi] : ranges)
            b.box.push_back({lo, hi});
        return b;
    }

    /** Boxes of side `width` centred on the points of a curve, sampled densely enough that
        consecutive boxes overlap. */
    void addCurve(std::vector<solver::SolutionBox> &boxes, int count, double width,
                  const std::function<Eigen::Vector3d(double)> &curve)
    {
        for (int k = 0; k < count; ++k)
        {
            const Eigen::Vector3d p = curve(static_cast<double>(k) / count);
            boxes.push_back(box({{p.x() - width / 2, p.x() + width / 2},
                                 {p.y() - width / 2, p.y() + width / 2},
                                 {p.z() - width / 2, p.z() + width / 2}}));
        }
    }
}

TEST(BoxClustering, TouchingBoxesJoinAndSeparatedOnesDoNot)
{
    std::vector<solver::SolutionBox> boxes = {
        box({{0, 1}, {0, 1}}),
        box({{1, 2}, {0.5, 1.5}}),        // shares the face x = 1 with the first
        box({{2 + 1e-6, 3}, {0, 1}}),     // 1e-6 away from the second: a new cluster
        box({{2.5, 3.5}, {0.9, 1.9}}),    // overlaps the third
        box({{10, 11}, {10, 11}}),
    };
    const auto clusters = mechanisms::clusterBoxes(boxes, 2);
    ASSERT_EQ(clusters.size(), 3u);
    EXPECT_EQ(clusters[0].boxes, (std::vector<int>{0, 1}));
    EXPECT_EQ(clusters[1].boxes, (std::vector<int>{2, 3}));
    EXPECT_EQ(clusters[2].boxes, (std::vector<int>{4}));
    EXPECT_DOUBLE_EQ(clusters[1].hull[0].lo, 2 + 1e-6);
    EXPECT_DOUBLE_EQ(clusters[1].hull[1].hi, 1.9);
    // A coarser tolerance bridges the 1e-6 gap.
    EXPECT_EQ(mechanisms::clusterBoxes(boxes, 2, 1e-6).size(), 2u);
}

TEST(BoxClustering, OnlyTheFirstDimensionsCount)
{
    // The same configuration with λ and −λ (the third variable) is one cluster.
    std::vector<solver::SolutionBox> boxes = {box({{0, 1}, {0, 1}, {0.9, 1}}), box({{0.5, 1.5}, {0, 1}, {-1, -0.9}})};
    EXPECT_EQ(mechanisms::clusterBoxes(boxes, 2).size(), 1u);
    EXPECT_EQ(mechanisms::clusterBoxes(boxes, 3).size(), 2u);
}

TEST(BoxClustering, TheCentralBoxIsNearestTheMean)
{
    std::vector<solver::SolutionBox> boxes;
    for (int k = 0; k < 9; ++k)
        boxes.push_back(box({{k * 0.1, (k + 1) * 0.1}, {0, 0.1}}));
    const auto clusters = mechanisms::clusterBoxes(boxes, 2);
    ASSERT_EQ(clusters.size(), 1u);
    EXPECT_EQ(clusters[0].centralBox, 4);
}

TEST(BoxClustering, HundredThousandBoxesOnTwoLinkedHelicesAndARing)
{
    // Two interleaved helices joined by a bridge, and a separate ring: 2 clusters.
    std::vector<solver::SolutionBox> boxes;
    const int n = 40000;
    const double width = 0.01;
    auto helix = [](double phase) {
        return [phase](double t) {
            const double a = 20 * M_PI * t + phase;
            return Eigen::Vector3d(std::cos(a), std::sin(a), 4 * t);
        };
    };
    addCurve(boxes, n, width, helix(0.0));
    addCurve(boxes, n, width, helix(M_PI));
    addCurve(boxes, 400, width, [](double t) { return Eigen::Vector3d(2 * t - 1, 0, 0); });  // bridge at z = 0
    addCurve(boxes, 20000, width, [](double t) {
        return Eigen::Vector3d(5 + std::cos(2 * M_PI * t), std::sin(2 * M_PI * t), 2);
    });
    std::reverse(boxes.begin(), boxes.end());  // not in curve order
    const auto start = std::chrono::steady_clock::now();
    const auto clusters = mechanisms::clusterBoxes(boxes, 3);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(clusters.size(), 2u);
    EXPECT_EQ(clusters[0].boxes.size(), 20000u);
    EXPECT_EQ(clusters[1].boxes.size(), 2u * n + 400u);
    EXPECT_LT(seconds, 5.0);
}

TEST(SingularPoints, BoxesAroundTheSixThreeSliderSingularitiesGiveSixClassifiedPoints)
{
    // Boxes of side 0.02 around the six forward-singular configurations, each with both ±λ
    // (method.md 1.5), every one split in two along y_A: 24 boxes, 6 clusters.
    const auto file = test::loadModel("three-slider");
    const auto &f = *file.formulation;
    const auto s = mechanisms::buildSingularitySystem(f, SingularitySet::Forward);
    struct Known
    {
        Eigen::Vector3d q;
        Eigen::Vector2d lambda;  // ker L_y = ker [0 2x_C; 2y_B 2x_C]
        std::vector<SingularitySet> types;
    };
    using S = SingularitySet;
    std::vector<Known> known;
    for (const double yA : {1.0, -1.0})
        for (const double yB : {1.0, -1.0})
            known.push_back({{yA, yB, 0}, {0, 1}, {S::Forward, S::Inverse, S::II, S::IO, S::RPM}});
    for (const double xC : {1.0, -1.0})
        known.push_back({{0, 0, xC}, {1, 0}, {S::Forward, S::Inverse, S::RI, S::RO, S::IIM}});
    solver::BoxSet set;
    set.variables = s.system.variableNames();
    const double h = 0.01;
    for (const Known &k : known)
        for (const double sign : {1.0, -1.0})
            for (const double half : {0.0, 1.0})
            {
                solver::SolutionBox b;
                // Off-centre boxes: Newton has to work.
                const Eigen::VectorXd c = (Eigen::VectorXd(5) << k.q, sign * k.lambda).finished() +
                                          Eigen::VectorXd::Constant(5, 0.003);
                for (int i = 0; i < 5; ++i)
                    b.box.push_back({c[i] - h, c[i] + h});
                b.box[0] = half == 0.0 ? solver::Interval{c[0] - h, c[0]} : solver::Interval{c[0], c[0] + h};
                set.boxes.push_back(b);
            }
    const auto points = mechanisms::singularPoints(f, s, set);
    ASSERT_EQ(points.clusters.size(), 6u);
    ASSERT_EQ(points.points.size(), 6u);  // small clusters: representatives only
    std::vector<bool> found(known.size(), false);
    for (const auto &p : points.points)
    {
        EXPECT_TRUE(p.converged) << p.q.transpose() << " residual " << p.systemResidual;
        EXPECT_TRUE(p.representative);
        EXPECT_EQ(points.clusters[p.cluster].boxes.size(), 4u);
        for (std::size_t k = 0; k < known.size(); ++k)
            if ((p.q - known[k].q).norm() < 1e-6)
            {
                found[k] = true;
                EXPECT_EQ(p.types, known[k].types) << p.q.transpose();
            }
        ASSERT_TRUE(p.sigmaMinLy && p.sigmaMinLz);
        EXPECT_LT(*p.sigmaMinLy, 1e-6);
        EXPECT_LT(*p.sigmaMinLz, 1e-6);
    }
    EXPECT_EQ(std::count(found.begin(), found.end(), true), 6);
}

TEST(SingularPoints, ExtendedClustersGetOnePointPerBoxUpToTheCap)
{
    // The sinusoid's forward curve q3 = 0 (Sect. 5.4): a chain of boxes along q2.
    const auto file = test::loadModel("sinusoid");
    const auto &f = *file.formulation;
    const auto s = mechanisms::buildSingularitySystem(f, SingularitySet::Forward);
    solver::BoxSet set;
    set.variables = s.system.variableNames();
    for (int k = 0; k < 20; ++k)
    {
        const double q2 = 0.5 + 0.05 * k, q1 = 0.5 * std::cos(0.25 * q2 * q2);
        set.boxes.push_back({{{q1 - 0.02, q1 + 0.02}, {q2, q2 + 0.05}, {-0.02, 0.03}, {0.98, 1.0}}, false});
    }
    mechanisms::SingularPointsOptions options;
    options.maxPoints = 12;
    const auto points = mechanisms::singularPoints(f, s, set, options);
    ASSERT_EQ(points.clusters.size(), 1u);
    ASSERT_EQ(points.points.size(), 12u);
    EXPECT_TRUE(points.points[0].representative);
    for (const auto &p : points.points)
    {
        EXPECT_TRUE(p.converged);
        EXPECT_LT(std::abs(p.q[2]), 1e-9);          // on q3 = 0 (the nearest part of the set)
        EXPECT_LT(p.residual, 1e-12);
        EXPECT_LT(std::abs(*p.detLy), 1e-9);
        EXPECT_FALSE(p.sigmaMinLz.has_value());     // no outputs
        EXPECT_EQ(p.types.front(), SingularitySet::Forward);
    }
    EXPECT_THROW(mechanisms::singularPoints(f, mechanisms::buildSingularitySystem(f, SingularitySet::II), set),
                 std::invalid_argument);
}
