// Every bundled model: it loads, passes the mobility check, its seed converges to C, and its
// Jacobian matches central differences.
#include <cmath>

#include <gtest/gtest.h>

#include "TestModels.h"
#include "singularis/mechanisms/Kinematics.h"

using namespace singularis;

class BundledModel : public ::testing::TestWithParam<std::string>
{
};

TEST_P(BundledModel, SeedConvergesToTheConfigurationSpace)
{
    const auto file = test::loadModel(GetParam());
    ASSERT_FALSE(file.seed.empty()) << "every bundled model documents a seed";
    const auto c = mechanisms::solveConfiguration(*file.formulation, {}, file.seed);
    ASSERT_TRUE(c.converged);
    EXPECT_LT(file.formulation->system().residual(c.q), 1e-9);
    // Newton stayed near the documented seed: every seeded coordinate moved by less than 0.05·(1 + |v|)
    // (angles modulo 2π; a spatial orientation is compared as a rotation, since the azimuth of a
    // tilt-and-torsion triple is undefined at zero tilt).
    const auto &f = *file.formulation;
    for (const auto &[name, value] : file.seed)
    {
        const auto &coordinate = f.coordinates()[f.coordinateIndex(name)];
        const double got = f.coordinateValue(f.coordinateIndex(name), c.q);
        if (coordinate.type == mechanisms::NamedCoordinate::Type::Orientation)
            continue;
        double diff = std::abs(got - value);
        if (coordinate.type == mechanisms::NamedCoordinate::Type::Angle)
            diff = std::abs(std::remainder(got - value, 2 * M_PI));
        EXPECT_LT(diff, 0.05 * (1.0 + std::abs(value))) << name;
    }
    if (file.seed.count("out.phi"))
    {
        auto angle = [&](const char *n) { return f.coordinateValue(f.coordinateIndex(n), c.q); };
        const Eigen::Matrix3d R = mechanisms::tiltTorsionRotation(angle("out.phi"), angle("out.theta"), angle("out.sigma"));
        const Eigen::Matrix3d S = mechanisms::tiltTorsionRotation(file.seed.at("out.phi"), file.seed.at("out.theta"),
                                                                   file.seed.at("out.sigma"));
        EXPECT_LT((R - S).norm(), 0.05);
    }
}

TEST_P(BundledModel, PassesTheMobilityCheck)
{
    const auto file = test::loadModel(GetParam());
    const auto report = mechanisms::checkMobility(file);
    EXPECT_TRUE(report.assembled);
    EXPECT_EQ(report.velocityRows + report.mobility, report.velocityCols);
    if (file.formulation->hasInputs())
    {
        EXPECT_EQ(static_cast<int>(file.formulation->inputNames().size()), report.mobility);
    }
    if (file.formulation->hasOutputs())
    {
        EXPECT_EQ(file.formulation->outputDimension(), report.mobility);
    }
}

TEST_P(BundledModel, SparseJacobianMatchesCentralDifferences)
{
    const auto file = test::loadModel(GetParam());
    const auto &system = file.formulation->system();
    const auto c = mechanisms::findAssembly(*file.formulation, file.seed);
    // A generic point near C, off it, so that no term vanishes by accident.
    Eigen::VectorXd x = c.q;
    for (Eigen::Index i = 0; i < x.size(); ++i)
        x[i] += 1e-3 * std::sin(1.0 + 7.0 * i) * (1.0 + std::abs(x[i]));
    const Eigen::MatrixXd J(system.jacobian(x));
    double worst = 0.0;
    for (Eigen::Index k = 0; k < x.size(); ++k)
    {
        const double h = 1e-6 * (1.0 + std::abs(x[k]));
        Eigen::VectorXd xp = x, xm = x;
        xp[k] += h;
        xm[k] -= h;
        const Eigen::VectorXd d = (system.evaluate(xp) - system.evaluate(xm)) / (2 * h);
        for (Eigen::Index i = 0; i < d.size(); ++i)
            worst = std::max(worst, std::abs(J(i, k) - d[i]) / std::max(1.0, std::abs(d[i])));
    }
    EXPECT_LT(worst, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Models, BundledModel, ::testing::ValuesIn(test::bundledModels()),
                         [](const auto &info) {
                             std::string n = info.param;
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });
