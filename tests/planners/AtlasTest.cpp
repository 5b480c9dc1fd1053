// Henderson's atlas (Sect. 5.3) on the unit sphere, where everything is known in closed form.
#include <random>

#include <gtest/gtest.h>

#include <ompl/base/Constraint.h>

#include "singularis/planners/Atlas.h"

using singularis::planners::Atlas;
using singularis::planners::AtlasParameters;

namespace
{
    class Sphere final : public ompl::base::Constraint
    {
    public:
        Sphere() : ompl::base::Constraint(3, 1, 1e-12)
        {
        }
        void function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const override
        {
            out[0] = x.squaredNorm() - 1.0;
        }
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const override
        {
            out = 2.0 * x.transpose();
        }
    };

    /** An atlas of the unit sphere in the domain [−2, 2]² × [zMin, 2]. */
    std::unique_ptr<Atlas> sphereAtlas(double r, double zMin = -2.0, std::size_t maxMemory = 0)
    {
        ompl::base::RealVectorBounds bounds(3);
        bounds.setLow(-2.0);
        bounds.setHigh(2.0);
        bounds.setLow(2, zMin);
        AtlasParameters p;
        p.radius = r;
        p.epsilon = 0.1;
        p.maxMemory = maxMemory;
        return std::make_unique<Atlas>(std::make_shared<Sphere>(), bounds, p);
    }

    /** What Atlas::memoryBytes() should be: every chart's own bytes and its centre in the k-d tree. */
    std::size_t chartBytes(const Atlas &atlas)
    {
        std::size_t bytes = 0;
        for (std::size_t i = 0; i < atlas.chartCount(); ++i)
            bytes += atlas.chart(static_cast<int>(i)).memoryBytes() + 3 * sizeof(double);
        return bytes;
    }
}

TEST(Atlas, ChartsHaveOrthonormalTangentBasesAndPsiInvertsPsiInverse)  // (5.6)–(5.8)
{
    auto atlas = sphereAtlas(0.3);
    const int c = atlas->addChart(Eigen::Vector3d(0.0, 0.0, 1.0));
    ASSERT_EQ(c, 0);
    const auto &chart = atlas->chart(c);
    EXPECT_LT((chart.basis().transpose() * chart.basis() - Eigen::Matrix2d::Identity()).norm(), 1e-12);
    EXPECT_LT((chart.basis().transpose() * chart.centre()).norm(), 1e-12);  // F_x Φ = 2 x_iᵀ Φ = 0
    Eigen::VectorXd x(3);
    const Eigen::Vector2d s(0.2, -0.1);
    ASSERT_TRUE(atlas->psi(c, s, x));
    EXPECT_NEAR(x.norm(), 1.0, 1e-12);
    EXPECT_LT((chart.psiInverse(x) - s).norm(), 1e-12);  // x is the orthogonal projection (5.7)
    EXPECT_EQ(atlas->addChart(Eigen::Vector3d(0.0, 0.0, 0.0)), -1);  // F_x = 0: no tangent space
}

TEST(Atlas, FullAtlasCoversTheWholeSphereWithoutHoles)  // Sect. 5.3, Fig. 5.4
{
    auto atlas = sphereAtlas(0.3);
    atlas->addChart(Eigen::Vector3d(0.0, 0.0, -1.0));
    ASSERT_TRUE(atlas->expandAll(ompl::base::plannerNonTerminatingCondition()));
    // The balls cover the sphere of area 4π with overlaps: more charts than 4π/(π r²).
    EXPECT_GT(atlas->chartCount(), static_cast<std::size_t>(4.0 / (0.3 * 0.3)));
    EXPECT_LT(atlas->chartCount(), 600u);
    EXPECT_EQ(atlas->frontierCount(), 0u);
    for (std::size_t i = 0; i < atlas->chartCount(); ++i)
    {
        const auto &chart = atlas->chart(static_cast<int>(i));
        EXPECT_NEAR(chart.centre().norm(), 1.0, 1e-10);
        EXPECT_TRUE(chart.closed());
        EXPECT_GE(chart.neighbours().size(), 3u);
    }
    // Every point of the sphere lies in the domain of some chart.
    std::mt19937 rng(11);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int k = 0; k < 500; ++k)
    {
        const Eigen::Vector3d p = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        EXPECT_GE(atlas->owningChart(p), 0) << p.transpose();
    }
}

TEST(Atlas, TracksTheMemoryOfItsChartsAndStopsAtTheMemoryBound)
{
    // The full atlas of the sphere: the running count equals the sum over the charts, whose
    // domains kept growing as later neighbours cut them.
    auto full = sphereAtlas(0.3);
    full->addChart(Eigen::Vector3d(0.0, 0.0, -1.0));
    ASSERT_TRUE(full->expandAll(ompl::base::plannerNonTerminatingCondition()));
    EXPECT_FALSE(full->memoryFull());
    EXPECT_EQ(full->memoryBytes(), chartBytes(*full));
    EXPECT_GT(full->memoryBytes(), full->chartCount() * sizeof(singularis::planners::Chart));

    // Bounded by a third of that, the same expansion stops (false, as at max_charts) once the
    // charts hold the bound, with fewer charts and the count still exact.
    const std::size_t bound = full->memoryBytes() / 3;
    auto bounded = sphereAtlas(0.3, -2.0, bound);
    bounded->addChart(Eigen::Vector3d(0.0, 0.0, -1.0));
    EXPECT_FALSE(bounded->expandAll(ompl::base::plannerNonTerminatingCondition()));
    EXPECT_TRUE(bounded->memoryFull());
    EXPECT_TRUE(bounded->full());
    EXPECT_GE(bounded->memoryBytes(), bound);
    EXPECT_EQ(bounded->memoryBytes(), chartBytes(*bounded));
    EXPECT_LT(bounded->chartCount(), full->chartCount() / 2);
    EXPECT_GT(bounded->chartCount(), full->chartCount() / 6);
}

TEST(Atlas, ChartsOutsideTheDomainAreClosedAndNotExpanded)  // Sect. 5.3, closed charts
{
    auto atlas = sphereAtlas(0.2, 0.5);  // D keeps the cap z ≥ 0.5 only
    atlas->addChart(Eigen::Vector3d(0.0, 0.0, 1.0));
    ASSERT_TRUE(atlas->expandAll(ompl::base::plannerNonTerminatingCondition()));
    std::size_t outside = 0;
    for (std::size_t i = 0; i < atlas->chartCount(); ++i)
    {
        const auto &chart = atlas->chart(static_cast<int>(i));
        EXPECT_TRUE(chart.closed());
        if (!chart.inDomain())
        {
            ++outside;
            EXPECT_GT(chart.centre()[2], 0.5 - 0.2 - 1e-9);  // one step beyond the boundary at most
        }
    }
    EXPECT_GT(outside, 0u);
    EXPECT_LT(atlas->chartCount(), 200u);  // the cap only, not the sphere
}

TEST(Atlas, RefinedSegmentsStayOnTheManifoldAndWithinDelta)
{
    auto atlas = sphereAtlas(0.3);
    const int c = atlas->addChart(Eigen::Vector3d(1.0, 0.0, 0.0));
    Eigen::VectorXd to(3);
    ASSERT_TRUE(atlas->psi(c, Eigen::Vector2d(0.25, 0.2), to));
    std::vector<Eigen::VectorXd> points;
    ASSERT_TRUE(atlas->refineSegment(c, atlas->chart(c).centre(), to, 0.01, points));
    EXPECT_GE(points.size(), 30u);
    Eigen::VectorXd previous = atlas->chart(c).centre();
    for (const auto &p : points)
    {
        EXPECT_NEAR(p.norm(), 1.0, 1e-11);
        EXPECT_LE((p - previous).norm(), 0.01 + 1e-12);
        previous = p;
    }
    EXPECT_LT((points.back() - to).norm(), 1e-10);
}

TEST(Atlas, ASegmentEndsAtItsEndPointItselfWhenThatIsOnTheManifold)
{
    auto atlas = sphereAtlas(0.3);
    const int c = atlas->addChart(Eigen::Vector3d(1.0, 0.0, 0.0));
    Eigen::VectorXd to(3);
    ASSERT_TRUE(atlas->psi(c, Eigen::Vector2d(0.2, -0.1), to));
    std::vector<Eigen::VectorXd> points;
    ASSERT_TRUE(atlas->refineSegment(c, atlas->chart(c).centre(), to, 0.05, points));
    ASSERT_GE(points.size(), 4u);
    for (int k = 0; k < 3; ++k)
        EXPECT_EQ(points.back()[k], to[k]);  // not a re-projection of it
    // Off M (‖F‖ = 0.02 ≫ the tolerance 1e-12), the end is projected through the chart instead.
    const Eigen::VectorXd off = 1.01 * to;
    points.clear();
    ASSERT_TRUE(atlas->refineSegment(c, atlas->chart(c).centre(), off, 0.05, points));
    EXPECT_NEAR(points.back().norm(), 1.0, 1e-11);
    EXPECT_GT((points.back() - off).norm(), 5e-3);
}
