// The box-set checker's R-tree lookup against a linear scan, and its two modes.
#include <random>

#include <gtest/gtest.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "singularis/state_spaces/BoxSetValidityChecker.h"

using namespace singularis;

namespace
{
    solver::BoxSet randomBoxes(int dimension, int count, std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> centre(-1.0, 1.0), half(0.01, 0.2);
        solver::BoxSet set;
        for (int k = 0; k < count; ++k)
        {
            solver::SolutionBox b;
            for (int i = 0; i < dimension + 2; ++i)  // two trailing λ-like variables, not read
            {
                const double c = centre(rng), h = half(rng);
                b.box.push_back({c - h, c + h});
            }
            set.boxes.push_back(b);
        }
        return set;
    }
}

TEST(BoxSetValidityChecker, RTreeLookupAgreesWithALinearScan)
{
    std::mt19937 rng(7);
    for (const int dimension : {2, 6, 14})
    {
        const solver::BoxSet set = randomBoxes(dimension, 300, rng);
        const double margin = 0.05;
        const auto si = std::make_shared<ompl::base::SpaceInformation>(
            std::make_shared<ompl::base::RealVectorStateSpace>(dimension));
        const state_spaces::BoxSetValidityChecker avoid(si, set, dimension, margin,
                                                        state_spaces::BoxSetValidityChecker::Mode::Avoid);
        const state_spaces::BoxSetValidityChecker require(si, set, dimension, margin,
                                                          state_spaces::BoxSetValidityChecker::Mode::Require);
        EXPECT_EQ(avoid.boxCount(), 300u);
        // Points near box corners and uniform points, so that both answers occur.
        std::uniform_real_distribution<double> u(-1.2, 1.2);
        int inside = 0;
        for (int n = 0; n < 4000; ++n)
        {
            Eigen::VectorXd q(dimension);
            const solver::Box &near = set.boxes[n % set.boxes.size()].box;
            for (int i = 0; i < dimension; ++i)
                q[i] = n % 2 ? u(rng) : near[i].hi + margin * (u(rng) / 1.2);
            bool scan = false;
            for (const solver::SolutionBox &b : set.boxes)
            {
                bool in = true;
                for (int i = 0; i < dimension; ++i)
                    in = in && q[i] >= b.box[i].lo - margin && q[i] <= b.box[i].hi + margin;
                scan = scan || in;
            }
            inside += scan;
            ASSERT_EQ(avoid.contains(q), scan) << "dimension " << dimension << ", point " << n;
            EXPECT_EQ(avoid.isValid(q), !scan);
            EXPECT_EQ(require.isValid(q), scan);
        }
        EXPECT_GT(inside, 100);
        EXPECT_LT(inside, 3900);
    }
}

TEST(BoxSetValidityChecker, RejectsANegativeMargin)
{
    std::mt19937 rng(1);
    const auto si = std::make_shared<ompl::base::SpaceInformation>(std::make_shared<ompl::base::RealVectorStateSpace>(2));
    EXPECT_THROW(state_spaces::BoxSetValidityChecker(si, randomBoxes(2, 3, rng), 2, -0.1,
                                                     state_spaces::BoxSetValidityChecker::Mode::Avoid),
                 std::invalid_argument);
}
