// The velocity equation built by screw theory (Table 3.1, (3.12)–(3.13)) has the same kernel as the
// derivative of the loop equations along C-space curves: at random regular configurations, joint
// rates and output velocities measured by finite differences along curves of C satisfy L·m = 0,
// and they span ker L.
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "TestModels.h"
#include "singularis/mechanisms/JointFormulation.h"
#include "singularis/mechanisms/Kinematics.h"

using namespace singularis;
using mechanisms::JointType;

namespace
{
    Eigen::Vector3d angularVelocity(const Eigen::Matrix3d &Rp, const Eigen::Matrix3d &Rm, const Eigen::Matrix3d &R, double h)
    {
        const Eigen::Matrix3d W = (Rp - Rm) / (2 * h) * R.transpose();  // Ṙ Rᵀ = [ω]×
        return {0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1))};
    }

    /** m = (m_u, m_v, m_p) along the curve of C through q with tangent t, by central differences. */
    Eigen::VectorXd measuredVelocity(const mechanisms::JointFormulation &f, const Eigen::VectorXd &q, const Eigen::VectorXd &t)
    {
        const double h = 1e-6;
        Eigen::VectorXd qp = q + h * t, qm = q - h * t;
        EXPECT_TRUE(solver::newtonSolve(f.system(), qp).converged);
        EXPECT_TRUE(solver::newtonSolve(f.system(), qm).converged);
        const auto &m = f.mechanism();
        const auto &L = f.velocity();
        Eigen::VectorXd v = Eigen::VectorXd::Zero(L.cols);
        auto pose = [&](int link, const Eigen::VectorXd &x) { return f.linkPose(link, x); };
        auto omega = [&](int link) {
            return angularVelocity(pose(link, qp).linear(), pose(link, qm).linear(), pose(link, q).linear(), h);
        };
        auto column = [&](const std::string &name) {
            const auto it = std::find(L.columnNames.begin(), L.columnNames.end(), name);
            EXPECT_NE(it, L.columnNames.end()) << name;
            return static_cast<int>(it - L.columnNames.begin());
        };
        for (const auto &j : m.joints)
        {
            const Eigen::Vector3d w = omega(j.second) - omega(j.first);  // relative, in F1
            const Eigen::Matrix3d Ra = pose(j.first, q).linear();
            switch (j.type)
            {
                case JointType::Revolute:
                    v[column(j.name)] = m.planar ? w.z() : w.dot(Ra * j.axisFirst);
                    break;
                case JointType::Prismatic:
                {
                    const int c = f.coordinateIndex(j.name);
                    v[column(j.name)] = (f.coordinateValue(c, qp) - f.coordinateValue(c, qm)) / (2 * h);
                    break;
                }
                case JointType::Spherical:
                    v[column(j.name + ".x")] = w.x();
                    v[column(j.name + ".y")] = w.y();
                    v[column(j.name + ".z")] = w.z();
                    break;
                case JointType::Universal:
                {
                    Eigen::Matrix<double, 3, 2> ab;
                    ab.col(0) = Ra * j.axisFirst;
                    ab.col(1) = pose(j.second, q).linear() * j.axisSecond;
                    const Eigen::Vector2d rates = ab.colPivHouseholderQr().solve(w);
                    v[column(j.name + ".a")] = rates[0];
                    v[column(j.name + ".b")] = rates[1];
                    break;
                }
            }
        }
        const auto &out = m.output;
        if (out.type == mechanisms::Output::Type::Point)
        {
            const Eigen::Vector3d p = (pose(out.link, qp) * out.at - pose(out.link, qm) * out.at) / (2 * h);
            for (int i = 0; i < (m.planar ? 2 : 3); ++i)
                v[L.outputColumns[i]] = p[i];
        }
        else if (out.type == mechanisms::Output::Type::Pose)
        {
            const Eigen::Vector3d r = pose(out.link, q).translation();
            const Eigen::Vector3d rdot = (pose(out.link, qp).translation() - pose(out.link, qm).translation()) / (2 * h);
            const Eigen::Vector3d w = omega(out.link);
            const Eigen::Vector3d vO = rdot - w.cross(r);  // velocity of the body point at the origin O
            if (m.planar)
                v.head(3) << vO.x(), vO.y(), w.z();
            else
                v.head(6) << vO, w;
        }
        return v;
    }
}

class JointFormModel : public ::testing::TestWithParam<std::string>
{
};

TEST_P(JointFormModel, ScrewVelocityEquationHasTheKernelOfTheCSpaceTangents)
{
    auto file = test::loadModel(GetParam());
    const auto report = mechanisms::checkMobility(file);
    const auto &f = dynamic_cast<const mechanisms::JointFormulation &>(*file.formulation);
    const int n = report.mobility;
    std::mt19937 rng(7);
    int tested = 0;
    for (int attempt = 0; attempt < 40 && tested < 3; ++attempt)
    {
        // A random configuration: perturb the seed's inputs (so it stays in the workspace) and solve.
        std::map<std::string, double> inputs;
        for (const auto &name : f.inputNames())
            inputs[name] = file.seed.at(name) + std::uniform_real_distribution<double>(-0.05, 0.05)(rng) *
                                                    (1.0 + std::abs(file.seed.at(name)));
        const auto c = mechanisms::solveConfiguration(f, inputs, file.seed);
        if (!c.converged)
            continue;
        Eigen::MatrixXd J;
        f.system().denseJacobian(c.q, J);
        Eigen::FullPivLU<Eigen::MatrixXd> lu(J);
        lu.setThreshold(1e-10);
        const Eigen::MatrixXd T = lu.kernel();
        if (T.cols() != n)
            continue;  // not a regular point of C
        const Eigen::MatrixXd L = f.velocity().evaluate(c.q);
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(L);
        const auto &sv = svd.singularValues();
        if (sv[L.rows() - 1] < 1e-6 * sv[0])
            continue;  // a singular configuration (L rank deficient): skip
        ++tested;
        Eigen::MatrixXd M(L.cols(), n);
        for (int k = 0; k < n; ++k)
        {
            M.col(k) = measuredVelocity(f, c.q, T.col(k).normalized());
            EXPECT_LT((L * M.col(k)).norm(), 1e-6 * L.norm() * M.col(k).norm()) << "direction " << k;
        }
        // ker L has dimension n and the measured velocities span it.
        EXPECT_EQ(L.cols() - L.rows(), n);
        Eigen::JacobiSVD<Eigen::MatrixXd> msvd(M);
        EXPECT_GT(msvd.singularValues()[n - 1], 1e-4 * msvd.singularValues()[0]);
    }
    EXPECT_EQ(tested, 3) << "found too few regular configurations";
}

namespace
{
    std::vector<std::string> jointFormModels()
    {
        std::vector<std::string> names;
        for (const auto &name : test::bundledModels())
            if (test::loadModel(name).formulation->isJointForm())
                names.push_back(name);
        return names;
    }
}

INSTANTIATE_TEST_SUITE_P(Models, JointFormModel, ::testing::ValuesIn(jointFormModels()), [](const auto &info) {
    std::string n = info.param;
    std::replace(n.begin(), n.end(), '-', '_');
    return n;
});
