// Classification of configurations into the singularity types of Sect. 2.1 and 2.3: the tables of
// the 3-slider (Sect. 2.4) and the RPM points of the 2-DOF mechanism (Sect. 3.5.3).
#include <cmath>
#include <complex>

#include <gtest/gtest.h>

#include "TestModels.h"
#include "singularis/mechanisms/Kinematics.h"
#include "singularis/mechanisms/SingularityClassification.h"

using namespace singularis;
using mechanisms::SingularitySet;
using S = SingularitySet;

namespace
{
    std::vector<S> classify(const mechanisms::Formulation &f, const Eigen::VectorXd &q)
    {
        EXPECT_LT(f.system().residual(q), 1e-12) << q.transpose();
        return mechanisms::classifyConfiguration(f, q);
    }

    std::string names(const std::vector<S> &types)
    {
        std::string s;
        for (const S t : types)
            s += toString(t) + " ";
        return s;
    }
}

TEST(ThreeSliderClassification, EqualLengthsGiveTheTypesOfTheBook)
{
    const auto file = test::loadModel("three-slider");
    const auto &f = *file.formulation;
    for (const double yA : {1.0, -1.0})
        for (const double yB : {1.0, -1.0})
            EXPECT_EQ(classify(f, Eigen::Vector3d(yA, yB, 0)),
                      (std::vector<S>{S::Forward, S::Inverse, S::II, S::IO, S::RPM}))
                << yA << " " << yB;
    for (const double xC : {1.0, -1.0})
        EXPECT_EQ(classify(f, Eigen::Vector3d(0, 0, xC)), (std::vector<S>{S::Forward, S::Inverse, S::RI, S::RO, S::IIM}))
            << names(classify(f, Eigen::Vector3d(0, 0, xC)));
    // A regular point of each ellipse.
    EXPECT_TRUE(classify(f, Eigen::Vector3d(0.6, 0.6, 0.8)).empty());
    EXPECT_TRUE(classify(f, Eigen::Vector3d(-0.28, 0.28, -0.96)).empty());
}

TEST(ThreeSliderClassification, UnequalLengthsGiveTheTypesOfTheBook)
{
    const auto file = test::loadModel("three-slider-unequal");
    const auto &f = *file.formulation;
    for (const double yA : {1.0, -1.0})
        for (const double yB : {0.8, -0.8})
            EXPECT_EQ(classify(f, Eigen::Vector3d(yA, yB, 0)),
                      (std::vector<S>{S::Forward, S::Inverse, S::II, S::IO, S::RPM}));
    // (±0.6, 0, ±0.8): forward only, RO and II; no RI, no IIM anywhere.
    for (const double yA : {0.6, -0.6})
        for (const double xC : {0.8, -0.8})
            EXPECT_EQ(classify(f, Eigen::Vector3d(yA, 0, xC)), (std::vector<S>{S::Forward, S::RO, S::II}))
                << names(classify(f, Eigen::Vector3d(yA, 0, xC)));
    EXPECT_TRUE(classify(f, Eigen::Vector3d(0.8, std::sqrt(0.28), 0.6)).empty());
}

TEST(ThreeSliderClassification, TheToleranceIsRelativeToTheScaleOfL)
{
    // 1e-9 away from the RPM point (1, 1, 0) along C: det L_y = −4 x_C y_B ≈ 4e-9 is "zero" at
    // tolerance 1e-7 but not at 1e-12.
    const auto file = test::loadModel("three-slider");
    const auto &f = *file.formulation;
    const double xC = 1e-9, y = std::sqrt(1 - xC * xC);
    EXPECT_FALSE(mechanisms::classifyConfiguration(f, Eigen::Vector3d(y, y, xC), 1e-7).empty());
    EXPECT_TRUE(mechanisms::classifyConfiguration(f, Eigen::Vector3d(y, y, xC), 1e-12).empty());
}

TEST(TwoDofClassification, TheEightRPMConfigurationsAreIIAndIOButNotRIRONorIIM)
{
    // Eq. (3.38) with kC = 2/3, kE = 3 (method.md 2.6.3): θA = ±60°, θB = θD = ±120°,
    // θC ∈ {θD, θD + 180°}, and the two positions of the dyad (θE, θG) closing the second loop:
    // 2 e^{iθG} − 3 e^{iθE} = w with w = 1 − 2 e^{iθD} − kC e^{iθC}.
    const auto file = test::loadModel("two-dof");
    const auto &f = *file.formulation;
    const auto &sys = f.system();
    const double kC = 2.0 / 3.0;
    int count = 0;
    std::vector<double> firstPairE;
    for (const double sign : {1.0, -1.0})
        for (const double offset : {0.0, M_PI})
            for (const double branch : {1.0, -1.0})
            {
                const double thA = sign * M_PI / 3, thD = sign * 2 * M_PI / 3, thB = thD;
                const double thC = std::remainder(thD + offset, 2 * M_PI);
                const std::complex<double> w = 1.0 - 2.0 * std::polar(1.0, thD) - kC * std::polar(1.0, thC);
                // |3 e^{iθE} + w| = 2 ⇒ cos(θE − arg w) = (4 − 9 − |w|²) / (6 |w|).
                const double thE = std::arg(w) + branch * std::acos((4 - 9 - std::norm(w)) / (6 * std::abs(w)));
                const double thG = std::arg((3.0 * std::polar(1.0, thE) + w) / 2.0);
                Eigen::VectorXd q(8);
                q[sys.variableIndex("thA")] = thA;
                q[sys.variableIndex("thB")] = thB;
                q[sys.variableIndex("thC")] = thC;
                q[sys.variableIndex("thD")] = thD;
                q[sys.variableIndex("thE")] = std::remainder(thE, 2 * M_PI);
                q[sys.variableIndex("thG")] = thG;
                q[sys.variableIndex("x")] = -2 * std::cos(thD) - kC * std::cos(thC);
                q[sys.variableIndex("y")] = -2 * std::sin(thD) - kC * std::sin(thC);
                EXPECT_EQ(classify(f, q), (std::vector<S>{S::Forward, S::Inverse, S::II, S::IO, S::RPM}))
                    << names(classify(f, q)) << " at " << q.transpose();
                if (sign > 0 && offset == 0.0)
                    firstPairE.push_back(q[sys.variableIndex("thE")] * 180 / M_PI);
                ++count;
            }
    EXPECT_EQ(count, 8);
    // The first pair of checks/outputs.txt: θE = 98.52° and −187.93° (≡ 172.07°).
    ASSERT_EQ(firstPairE.size(), 2u);
    EXPECT_NEAR(std::min(firstPairE[0], firstPairE[1]), 98.52, 0.01);
    EXPECT_NEAR(std::max(firstPairE[0], firstPairE[1]), 360 - 187.93, 0.01);
}

TEST(TwoDofClassification, TheSeedIsRegular)
{
    const auto file = test::loadModel("two-dof");
    const auto c = mechanisms::findAssembly(*file.formulation, file.seed);
    ASSERT_TRUE(c.converged);
    EXPECT_TRUE(mechanisms::classifyConfiguration(*file.formulation, c.q).empty());
}
