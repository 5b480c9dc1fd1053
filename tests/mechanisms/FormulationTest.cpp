#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "TestModels.h"
#include "singularis/mechanisms/InputError.h"
#include "singularis/mechanisms/JointFormulation.h"
#include "singularis/mechanisms/Kinematics.h"
#include "singularis/mechanisms/SingularitySystem.h"

using namespace singularis;
using mechanisms::JointType;

namespace
{
    mechanisms::Joint joint(const std::string &name, JointType type, int first, int second)
    {
        mechanisms::Joint j;
        j.name = name;
        j.type = type;
        j.first = first;
        j.second = second;
        return j;
    }

    /** A serial 2R arm: ground –A– a –B– b, links of length 1 and 0.5 along their x axes. */
    mechanisms::Mechanism twoRArm()
    {
        mechanisms::Mechanism m;
        m.name = "2R";
        m.links = {"ground", "a", "b"};
        mechanisms::Joint A = joint("A", JointType::Revolute, 0, 1);
        mechanisms::Joint B = joint("B", JointType::Revolute, 1, 2);
        B.atFirst = {1.0, 0.0, 0.0};
        m.joints = {A, B};
        m.output = {mechanisms::Output::Type::Point, 2, {0.5, 0.0, 0.0}};
        return m;
    }
}

TEST(ThreeSlider, VelocityEquationIsTheDerivativeOfEq218)
{
    const auto file = test::loadModel("three-slider-unequal");
    const auto &f = *file.formulation;
    const auto &L = f.velocity();
    ASSERT_EQ(L.rows, 2);
    ASSERT_EQ(L.cols, 3);
    // m = (m_u, m_v, m_p) = (v_B, v_A, v_C), Sect. 2.4.
    EXPECT_EQ(L.columnNames, (std::vector<std::string>{"yB", "yA", "xC"}));
    const Eigen::Vector3d q(0.37, -0.52, 0.81);  // (yA, yB, xC), any point: L = Φ_q everywhere
    const Eigen::MatrixXd got = L.evaluate(q);
    Eigen::MatrixXd expected(2, 3);
    expected << 0.0, 2 * 0.37, 2 * 0.81, 2 * -0.52, 0.0, 2 * 0.81;
    EXPECT_TRUE(got.isApprox(expected, 1e-15)) << got;
    const auto v = mechanisms::analyseVelocity(f, q);
    EXPECT_NEAR(v.detLy, -4.0 * 0.81 * -0.52, 1e-14);  // det L_y = −4 x_C y_B
    EXPECT_NEAR(v.detLz, 4.0 * 0.37 * 0.81, 1e-14);    // det L_z =  4 y_A x_C
}

TEST(ThreeSlider, ForwardKinematicsGivesTheAnalyticConfiguration)
{
    const auto file = test::loadModel("three-slider");
    const auto c = mechanisms::solveConfiguration(*file.formulation, {{"yA", 0.6}}, {{"yB", 0.5}, {"xC", 0.7}});
    ASSERT_TRUE(c.converged);
    // L1 = L2 = 1: x_C = ±0.8 and y_B = ±0.6; the seed picks (0.6, 0.8).
    EXPECT_NEAR(c.q[0], 0.6, 1e-12);
    EXPECT_NEAR(c.q[1], 0.6, 1e-12);
    EXPECT_NEAR(c.q[2], 0.8, 1e-12);
}

TEST(Formulation, SystemSizesMatchTheBook)
{
    struct Size
    {
        const char *model;
        std::size_t equations, variables;
    };
    for (const Size &s : {Size{"three-slider", 2, 3}, Size{"three-rrr", 11, 14}, Size{"gough-stewart", 30, 36},
                          Size{"two-dof", 6, 8}, Size{"sinusoid", 1, 3}})
    {
        const auto file = test::loadModel(s.model);
        EXPECT_EQ(file.formulation->system().numEquations(), s.equations) << s.model;
        EXPECT_EQ(file.formulation->system().numVariables(), s.variables) << s.model;
    }
    // 3-RRR: 9 one-DOF joints and n = 3, so L is 9 × 12 (3.27).
    const auto rrr = test::loadModel("three-rrr");
    EXPECT_EQ(rrr.formulation->loopCount(), 2);
    EXPECT_EQ(rrr.formulation->velocity().rows, 9);
    EXPECT_EQ(rrr.formulation->velocity().cols, 12);
}

TEST(Formulation, AuxiliaryVariablesAreMarkedAndStaySoInSingularitySystems)
{
    const auto file = mechanisms::loadMechanismFile(std::string(SINGULARIS_TEST_DATA_DIR) + "/auxiliary-circle.yaml");
    mechanisms::checkMobility(file);
    const solver::System &s = file.formulation->system();
    ASSERT_EQ(s.numVariables(), 3U);
    EXPECT_FALSE(s.variable(0).auxiliary);
    EXPECT_FALSE(s.variable(1).auxiliary);
    EXPECT_TRUE(s.variable(2).auxiliary);
    const auto forward = mechanisms::buildSingularitySystem(*file.formulation, mechanisms::SingularitySet::Forward);
    EXPECT_TRUE(forward.system.variable(2).auxiliary);
    EXPECT_FALSE(forward.system.variable(3).auxiliary);  // the first λ component
}

TEST(Formulation, UnderActuatedFiveBarIsRejected)
{
    const auto file = mechanisms::loadMechanismFile(std::string(SINGULARIS_TEST_DATA_DIR) + "/five-bar-underactuated.yaml");
    try
    {
        mechanisms::checkMobility(file);
        FAIL() << "an under-actuated five-bar must be rejected";
    }
    catch (const mechanisms::InputError &e)
    {
        EXPECT_NE(e.message().find("mobility 2 but 1 actuated"), std::string::npos) << e.what();
        EXPECT_NE(e.message().find("under-actuated"), std::string::npos) << e.what();
        EXPECT_GT(e.line(), 0);
    }
}

TEST(Formulation, JointLimitsAddOneAuxiliaryAndOneEquationEach)
{
    mechanisms::Mechanism m;
    m.name = "limited arm";
    m.planar = true;
    m.links = {"ground", "a", "b"};
    mechanisms::Joint A = joint("A", JointType::Revolute, 0, 1);
    A.limits = singularis::solver::Interval{-0.5, 1.5};
    mechanisms::Joint P = joint("P", JointType::Prismatic, 1, 2);
    P.axisFirst = Eigen::Vector3d::UnitX();
    P.limits = singularis::solver::Interval{0.2, 0.8};
    m.joints = {A, P};
    const mechanisms::JointFormulation f(m);
    // (c, s) of one rotation group (a and b share it), d_P, t_A, s_P; circle (3.23), (4.13), (4.14).
    EXPECT_EQ(f.system().numVariables(), 5u);
    EXPECT_EQ(f.system().numEquations(), 3u);
    // Inside the limits the configuration exists; Newton keeps t, s real.
    auto c = mechanisms::solveConfiguration(f, {{"A", 1.2}, {"P", 0.7}}, {});
    ASSERT_TRUE(c.converged);
    const double t = c.q[f.system().variableIndex("A.t")], s = c.q[f.system().variableIndex("P.s")];
    EXPECT_NEAR(t * t, std::cos(1.2 - 0.5) - std::cos(1.0), 1e-12);  // cos(θ − mid) = t² + cos(half)
    EXPECT_NEAR(s * s, 0.09 - 0.04, 1e-12);                          // (d − m)² + s² = h²
    // Outside the limits no configuration exists.
    c = mechanisms::solveConfiguration(f, {{"A", 1.7}, {"P", 0.7}}, {});
    EXPECT_FALSE(c.converged);
}

TEST(Formulation, PlanarJointAnglesAreRelativeAndCounterClockwise)
{
    const mechanisms::JointFormulation f(twoRArm());
    const auto c = mechanisms::solveConfiguration(f, {{"A", 0.3}, {"B", 0.5}}, {});
    ASSERT_TRUE(c.converged);
    const auto out = f.coordinateValues(c.q, true);
    EXPECT_NEAR(out.at("out.x"), std::cos(0.3) + 0.5 * std::cos(0.8), 1e-12);
    EXPECT_NEAR(out.at("out.y"), std::sin(0.3) + 0.5 * std::sin(0.8), 1e-12);
    EXPECT_NEAR(f.linkPose(2, c.q).translation().x(), std::cos(0.3), 1e-12);
}

TEST(Formulation, AJointAngleAtPiIsReportedAsPiNotMinusPi)
{
    // The 2R arm at A = π with the sine of link a's rotation exactly −0: atan2 says −π.
    const mechanisms::JointFormulation f(twoRArm());
    auto c = mechanisms::solveConfiguration(f, {{"A", M_PI}, {"B", 0.5}}, {});
    ASSERT_TRUE(c.converged);
    const int cosine = f.system().variableIndex("a.c"), sine = f.system().variableIndex("a.s");
    ASSERT_GE(cosine, 0);
    ASSERT_GE(sine, 0);
    c.q[cosine] = -1.0;
    c.q[sine] = -0.0;
    EXPECT_EQ(f.coordinateValue(f.coordinateIndex("A"), c.q), M_PI);
    // The torsion of a tilt-and-torsion triple too.
    const Eigen::Vector3d b = mechanisms::tiltTorsionAngles(mechanisms::tiltTorsionRotation(0.3, 0.7, -M_PI));
    EXPECT_GT(b[2], -M_PI);
    EXPECT_NEAR(std::abs(b[2]), M_PI, 1e-12);
}

TEST(Formulation, SpatialJointAnglesFollowTheDocumentedReference)
{
    // ground –A(z)– a –B– b, where B's axis is z in a but x in b: zero where C0 maps x_b onto z_a.
    mechanisms::Mechanism m;
    m.name = "spatial 2R";
    m.planar = false;
    m.links = {"ground", "a", "b"};
    mechanisms::Joint A = joint("A", JointType::Revolute, 0, 1);
    mechanisms::Joint B = joint("B", JointType::Revolute, 1, 2);
    B.atFirst = {1.0, 0.0, 0.0};
    B.axisFirst = Eigen::Vector3d::UnitY();
    B.axisSecond = Eigen::Vector3d::UnitX();
    m.joints = {A, B};
    m.output = {mechanisms::Output::Type::Point, 2, {0.0, 0.0, 0.7}};
    const mechanisms::JointFormulation f(m);
    // 2 rotations with (3.8)–(3.11) and 2 axis equations per revolute.
    EXPECT_EQ(f.system().numVariables(), 18u);
    EXPECT_EQ(f.system().numEquations(), 16u);
    const auto c = mechanisms::solveConfiguration(f, {{"A", 0.4}, {"B", -0.9}}, {});
    ASSERT_TRUE(c.converged);
    const Eigen::Matrix3d Ra = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d C0 = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Matrix3d Rb = Ra * Eigen::AngleAxisd(-0.9, Eigen::Vector3d::UnitY()).toRotationMatrix() * C0;
    const Eigen::Vector3d rb = Ra * Eigen::Vector3d(1.0, 0.0, 0.0);
    const Eigen::Vector3d expected = rb + Rb * Eigen::Vector3d(0.0, 0.0, 0.7);
    const auto out = f.coordinateValues(c.q, true);
    EXPECT_NEAR(out.at("out.x"), expected.x(), 1e-10);
    EXPECT_NEAR(out.at("out.y"), expected.y(), 1e-10);
    EXPECT_NEAR(out.at("out.z"), expected.z(), 1e-10);
    EXPECT_TRUE(f.linkPose(2, c.q).linear().isApprox(Rb, 1e-10));
    EXPECT_NEAR(f.coordinateValue(f.coordinateIndex("B"), c.q), -0.9, 1e-12);
}

TEST(Formulation, TiltTorsionAnglesRoundTrip)
{
    for (const Eigen::Vector3d &a : {Eigen::Vector3d(0.3, 0.7, -1.2), Eigen::Vector3d(-2.0, 2.5, 0.4),
                                    Eigen::Vector3d(0.0, 0.0, 0.9)})
    {
        const Eigen::Matrix3d R = mechanisms::tiltTorsionRotation(a[0], a[1], a[2]);
        const Eigen::Vector3d b = mechanisms::tiltTorsionAngles(R);
        EXPECT_TRUE(mechanisms::tiltTorsionRotation(b[0], b[1], b[2]).isApprox(R, 1e-12));
        EXPECT_NEAR(b[1], a[1], 1e-12);  // the tilt is in [0, π]
        // Third column: the symmetry axis (cφ sθ, sφ sθ, cθ).
        EXPECT_NEAR(R(0, 2), std::cos(a[0]) * std::sin(a[1]), 1e-12);
    }
}

TEST(ThreeRRR, ForwardKinematicsKeepsEveryLinkLength)
{
    const auto file = test::loadModel("three-rrr");
    const auto &f = dynamic_cast<const mechanisms::JointFormulation &>(*file.formulation);
    const auto &m = f.mechanism();
    std::map<std::string, double> inputs;
    for (const auto &n : f.inputNames())
        inputs[n] = file.seed.at(n) + 0.05;
    const auto c = mechanisms::solveConfiguration(f, inputs, file.seed);
    ASSERT_TRUE(c.converged);
    EXPECT_LT(c.residual, 1e-10);
    // Independently of the loop equations: each joint point seen from both of its links coincides.
    for (const auto &j : m.joints)
    {
        const Eigen::Vector3d a = f.linkPose(j.first, c.q) * j.atFirst;
        const Eigen::Vector3d b = f.linkPose(j.second, c.q) * j.atSecond;
        EXPECT_LT((a - b).norm(), 1e-9) << j.name;
    }
    for (const auto &n : f.inputNames())
        EXPECT_NEAR(f.coordinateValue(f.coordinateIndex(n), c.q), inputs.at(n), 1e-10);
}

TEST(ThreeRRR, InverseKinematicsInvertsForwardKinematics)
{
    const auto file = test::loadModel("three-rrr");
    const auto &f = *file.formulation;
    const auto fk = mechanisms::solveConfiguration(f, {{"J4", 2.65}, {"J5", 2.6}, {"J6", 2.55}}, file.seed);
    ASSERT_TRUE(fk.converged);
    const auto pose = f.coordinateValues(fk.q, true);
    const auto ik = mechanisms::solveConfiguration(f, pose, file.seed);
    ASSERT_TRUE(ik.converged);
    EXPECT_NEAR(f.coordinateValue(f.coordinateIndex("J4"), ik.q), 2.65, 1e-9);
    EXPECT_NEAR(f.coordinateValue(f.coordinateIndex("J5"), ik.q), 2.6, 1e-9);
    EXPECT_NEAR(f.coordinateValue(f.coordinateIndex("J6"), ik.q), 2.55, 1e-9);
}

TEST(GoughStewartJoints, InverseKinematicsPlacesThePlatformAtTheTiltTorsionPose)
{
    const auto file = test::loadModel("gough-stewart-joints");
    const auto &f = dynamic_cast<const mechanisms::JointFormulation &>(*file.formulation);
    const auto &m = f.mechanism();
    const std::map<std::string, double> pose = {{"out.x", 12.0}, {"out.y", -8.0}, {"out.z", 470.0},
                                                {"out.phi", 0.7}, {"out.theta", 0.12}, {"out.sigma", -0.05}};
    const auto ik = mechanisms::solveConfiguration(f, pose, file.seed);
    ASSERT_TRUE(ik.converged);
    EXPECT_LT(ik.residual, 1e-9);
    const int platform = m.output.link;
    const Eigen::Isometry3d T = f.linkPose(platform, ik.q);
    EXPECT_TRUE(T.linear().isApprox(mechanisms::tiltTorsionRotation(0.7, 0.12, -0.05), 1e-10));
    EXPECT_LT((T.translation() - Eigen::Vector3d(12.0, -8.0, 470.0)).norm(), 1e-9);
    for (const auto &j : m.joints)
    {
        const Eigen::Isometry3d A = f.linkPose(j.first, ik.q), B = f.linkPose(j.second, ik.q);
        Eigen::Vector3d pa = A * j.atFirst;
        if (j.type == JointType::Prismatic)
            pa += f.coordinateValue(f.coordinateIndex(j.name), ik.q) * (A.linear() * j.axisFirst);
        EXPECT_LT((pa - B * j.atSecond).norm(), 1e-8) << j.name;
        if (j.type == JointType::Universal)
        {
            EXPECT_NEAR((A.linear() * j.axisFirst).dot(B.linear() * j.axisSecond), 0.0, 1e-10) << j.name;
        }
        if (j.type == JointType::Prismatic)
        {
            EXPECT_TRUE(A.linear().isApprox(B.linear(), 1e-10)) << j.name;
        }
    }
    // Forward kinematics from the leg lengths found returns the same pose (same assembly branch).
    std::map<std::string, double> legs;
    for (const auto &n : f.inputNames())
        legs[n] = f.coordinateValue(f.coordinateIndex(n), ik.q);
    const auto fk = mechanisms::solveConfiguration(f, legs, pose);
    ASSERT_TRUE(fk.converged);
    EXPECT_TRUE(f.linkPose(platform, fk.q).isApprox(T, 1e-8));
}

TEST(Formulation, AFixedAngleFarFromTheSeedKeepsItsValueNotThatPlusPi)
{
    // sin(A − A*) = 0 also vanishes at A* + π: Newton from the seed (A = 1.05) lands there for
    // A* = −1, and the configuration must then come from continuation instead.
    const auto file = mechanisms::loadMechanismFile(singularis::test::modelPath("four-bar"));
    const mechanisms::Formulation &f = *file.formulation;
    for (const double target : {-1.0, -2.0, 2.5})
    {
        const auto c = mechanisms::solveConfiguration(f, {{"A", target}}, file.seed);
        ASSERT_TRUE(c.converged) << target;
        EXPECT_NEAR(std::remainder(f.coordinateValue(f.coordinateIndex("A"), c.q) - target, 2 * M_PI), 0.0, 1e-9) << target;
        Eigen::VectorXd phi(f.system().numEquations());
        f.system().evaluate(c.q, phi);
        EXPECT_LT(phi.cwiseAbs().maxCoeff(), 1e-9) << target;
    }
}
