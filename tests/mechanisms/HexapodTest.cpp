// The hexapod model of Sect. 6.1: the YAML section, tilt-and-torsion angles, the wrench frame
// conversions (6.21)-(6.22), the contact wrench's Minkowski-sum bound (Sect. 6.5) and the
// independent wrench-feasibility check.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "singularis/mechanisms/HexapodFile.h"
#include "singularis/mechanisms/InputError.h"
#include "singularis/mechanisms/WrenchFeasibility.h"

using namespace singularis::mechanisms;

namespace
{
    const std::string kHexacrane = std::string(SINGULARIS_MODELS_DIR) + "/hexacrane-sphere.yaml";

    Vector6d spherePose(double w1, double w2)
    {
        Vector6d u;
        u << 130 * std::cos(w1) * std::sin(w2), 130 * std::sin(w1) * std::sin(w2), 306 + 130 * std::cos(w2), w1, w2, 0;
        return u;
    }
}

TEST(HexapodFile, ReadsTheHexacraneSection)
{
    const HexapodFile f = loadHexapodFile(kHexacrane);
    const Hexapod &h = f.hexapod;
    EXPECT_EQ(f.name, "hexacrane-sphere");
    EXPECT_EQ(h.legs, Hexapod::Legs::Cable);
    EXPECT_EQ(h.units, "mm");
    EXPECT_NEAR((h.base[2] - Eigen::Vector3d(250 * std::sqrt(3.0), 250, 550)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((h.platform[3] - Eigen::Vector3d(0, 90, -75)).norm(), 0.0, 1e-9);
    for (int i = 0; i < 6; ++i)
    {
        EXPECT_EQ(h.lengthLimits[i].lo, 200);
        EXPECT_EQ(h.lengthLimits[i].hi, 600);
        EXPECT_EQ(h.forceLimits[i].lo, 0.1);
        EXPECT_EQ(h.forceLimits[i].hi, 6.58);
    }
    EXPECT_TRUE(h.wrench.shape.isApprox(1e4 * Matrix6d::Identity()));
    EXPECT_NEAR(h.wrench.center[2], -0.6 * 9.81, 1e-12);
    EXPECT_EQ(h.wrench.frame, WrenchFrame::Com);
    EXPECT_TRUE(isHexapodFile(kHexacrane));
    EXPECT_FALSE(isHexapodFile(std::string(SINGULARIS_MODELS_DIR) + "/gough-stewart.yaml"));
}

TEST(TiltTorsion, AxisIsAzimuthAndTiltAndDerivativesMatchCentralDifferences)
{
    const double phi = 0.7, theta = -0.4, sigma = 1.3;
    const Eigen::Matrix3d R = tiltTorsion(phi, theta, sigma);
    EXPECT_NEAR((R.col(2) - Eigen::Vector3d(std::cos(phi) * std::sin(theta), std::sin(phi) * std::sin(theta),
                                            std::cos(theta))).norm(), 0.0, 1e-15);
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
    // (φ, θ, σ) and (φ + π, −θ, σ) are the same orientation (Sect. 6.4).
    EXPECT_NEAR((tiltTorsion(phi + M_PI, -theta, sigma) - R).norm(), 0.0, 1e-14);
    const auto dR = tiltTorsionDerivatives(phi, theta, sigma);
    const double h = 1e-6;
    const double a[3] = {phi, theta, sigma};
    for (int k = 0; k < 3; ++k)
    {
        double p[3] = {a[0], a[1], a[2]}, m[3] = {a[0], a[1], a[2]};
        p[k] += h;
        m[k] -= h;
        const Eigen::Matrix3d fd = (tiltTorsion(p[0], p[1], p[2]) - tiltTorsion(m[0], m[1], m[2])) / (2 * h);
        EXPECT_NEAR((fd - dR[k]).norm(), 0.0, 1e-9) << k;
    }
}

TEST(TiltTorsion, AnglesWrapToMinusPiPiAndRIsTwoPiPeriodic)
{
    EXPECT_DOUBLE_EQ(wrapAngle(M_PI), M_PI);
    EXPECT_DOUBLE_EQ(wrapAngle(-M_PI), M_PI);
    EXPECT_NEAR(wrapAngle(1.5 * M_PI), -0.5 * M_PI, 1e-15);
    EXPECT_NEAR(wrapAngle(-3.0 + 2.0 * M_PI), -3.0, 1e-15);
    EXPECT_NEAR(wrapAngle(7.0), 7.0 - 2.0 * M_PI, 1e-15);
    EXPECT_DOUBLE_EQ(wrapAngle(0.3), 0.3);
    const Eigen::Matrix3d R = tiltTorsion(0.4, -2.9, 3.1);
    EXPECT_NEAR((tiltTorsion(0.4, -2.9 + 2 * M_PI, 3.1 - 2 * M_PI) - R).norm(), 0.0, 1e-14);
    EXPECT_NEAR((tiltTorsion(0.4, wrapAngle(-2.9 - 4 * M_PI), wrapAngle(3.1 + 2 * M_PI)) - R).norm(), 0.0, 1e-13);
}

TEST(WrenchTransform, MovesAForceAtAPointToItsMomentAboutTheOrigin)  // (6.21)-(6.22)
{
    const Eigen::Matrix3d R = tiltTorsion(0.3, 0.8, -0.5);
    const Eigen::Vector3d origin(10, -20, 300);
    const Matrix6d e = wrenchTransform(R, origin), inverse = inverseWrenchTransform(R, origin);
    EXPECT_NEAR((e * inverse - Matrix6d::Identity()).norm(), 0.0, 1e-12);
    // A pure force f^j at the origin of F_j: in F_i the force R f^j with moment origin × R f^j.
    Vector6d w;
    w << 1, 2, 3, 0, 0, 0;
    const Vector6d wi = e * w;
    const Eigen::Vector3d f = R * w.head<3>();
    EXPECT_NEAR((wi.head<3>() - f).norm(), 0.0, 1e-12);
    EXPECT_NEAR((wi.tail<3>() - origin.cross(f)).norm(), 0.0, 1e-9);
}

TEST(WrenchTransform, MapsTheEllipsoidSurfaceOntoTheBaseFrameEllipsoid)
{
    Hexapod h = loadHexapodFile(kHexacrane).hexapod;
    for (WrenchFrame frame : {WrenchFrame::Platform, WrenchFrame::Com})
    {
        h.wrench.frame = frame;
        h.wrench.com = Eigen::Vector3d(5, -7, 20);
        Matrix6d A = Matrix6d::Random();
        h.wrench.shape = A * A.transpose() + Matrix6d::Identity();
        h.wrench.center << 0.1, 0.2, -5, 3, -1, 2;
        const Vector6d pose = spherePose(0.55, 0.75);
        Eigen::Matrix3d Rk;
        Eigen::Vector3d ok;
        h.wrenchFrame(pose.head<3>(), tiltTorsion(pose[3], pose[4], pose[5]), Rk, ok);
        const Vector6d dw = Vector6d::Random();
        const Vector6d wk = h.wrench.center + dw / std::sqrt(dw.dot(h.wrench.shape * dw));  // on ∂K, frame k
        const Vector6d w1 = wrenchTransform(Rk, ok) * wk;
        const Vector6d d1 = w1 - h.baseWrenchCenter(pose);
        EXPECT_NEAR(d1.dot(h.baseWrenchShape(pose) * d1), 1.0, 1e-9);
    }
}

TEST(MinkowskiSumBound, MatchesTheHandComputedMinimumTraceEllipsoid)  // Sect. 6.5
{
    WrenchEllipsoid w, c;
    w.center << 0, 0, -5.886, 0, 0, 0;
    w.shape = 4.0 * Matrix6d::Identity();  // Q_w = I/4, tr 1.5
    c.center << 0.2, 0, -0.5, 0.1, 0, 0;
    c.shape = Matrix6d::Identity();
    c.shape(5, 5) = 0.25;  // Q_c = diag(1, 1, 1, 1, 1, 4), tr 9
    const WrenchEllipsoid sum = minkowskiSumBound(w, c);
    // β = sqrt(1.5 / 9) = 1/√6: Q_ii = (1 + √6)/4 + (1 + 1/√6) Q_c,ii.
    const double r6 = std::sqrt(6.0);
    const double q = (1.0 + r6) / 4.0, k = 1.0 + 1.0 / r6;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            EXPECT_NEAR(sum.shape(i, j), i != j ? 0.0 : 1.0 / (q + k * (i == 5 ? 4.0 : 1.0)), 1e-14) << i << " " << j;
    EXPECT_NEAR(sum.shape(0, 0), 0.44041, 1e-5);
    EXPECT_NEAR(sum.shape(5, 5), 0.15396, 1e-5);
    EXPECT_NEAR((sum.center - Vector6d((Vector6d() << 0.2, 0, -6.386, 0.1, 0, 0).finished())).norm(), 0.0, 1e-15);
    // tr Q = (sqrt tr Q_w + sqrt tr Q_c)².
    EXPECT_NEAR(sum.shape.inverse().trace(), std::pow(std::sqrt(1.5) + 3.0, 2), 1e-12);
    c.frame = WrenchFrame::Platform;
    EXPECT_THROW(minkowskiSumBound(w, c), std::invalid_argument);
}

TEST(MinkowskiSumBound, ContainsEverySumOfBoundaryPoints)
{
    std::mt19937 random(7);
    std::normal_distribution<double> normal;
    auto spd = [&] {
        Matrix6d A;
        for (int i = 0; i < 36; ++i)
            A(i / 6, i % 6) = normal(random);
        return Matrix6d(A * A.transpose() + 0.1 * Matrix6d::Identity());
    };
    auto unit = [&] {
        Vector6d z;
        for (int i = 0; i < 6; ++i)
            z[i] = normal(random);
        return Vector6d(z.normalized());
    };
    double worst = 0.0;
    for (int trial = 0; trial < 20; ++trial)
    {
        WrenchEllipsoid w, c;
        w.shape = spd();
        c.shape = 30.0 * spd();
        w.center = unit();
        c.center = 3.0 * unit();
        const WrenchEllipsoid sum = minkowskiSumBound(w, c);
        const Eigen::LLT<Matrix6d> lw(w.shape), lc(c.shape);
        for (int k = 0; k < 500; ++k)
        {
            // a point of ∂K_w plus a point of ∂K_c: (x − w0)ᵀ E (x − w0) = zᵀz = 1 with x − w0 = L⁻ᵀ z.
            const Vector6d a = w.center + lw.matrixU().solve(unit());
            const Vector6d b = c.center + lc.matrixU().solve(unit());
            const Vector6d d = a + b - sum.center;
            worst = std::max(worst, d.dot(sum.shape * d));
        }
        // The farthest point of the sum along a direction n: the sum of both support points Q n / sqrt(nᵀ Q n).
        const Vector6d n = unit();
        const Vector6d Qn = w.shape.inverse() * n, Pn = c.shape.inverse() * n;
        const Vector6d extreme = Qn / std::sqrt(n.dot(Qn)) + Pn / std::sqrt(n.dot(Pn));
        EXPECT_LE(extreme.dot(sum.shape * extreme), 1.0 + 1e-12);
    }
    EXPECT_LE(worst, 1.0 + 1e-12);
    EXPECT_GT(worst, 0.2);  // the samples reach well out towards the bound
}

TEST(MinkowskiSumBound, IsTightOnTheAxesWhoseRatioIsBeta)
{
    // Aligned ellipsoids, semi-axes a_i = 1 and c = (1, √1.5, √0.5, 1, 1, 1): β = sqrt(6/6) = 1, and
    // the bound's semi-axis sqrt(2 a_i² + 2 c_i²) equals the sum's a_i + c_i where c_i = a_i β.
    WrenchEllipsoid w, c;
    const Vector6d cAxes = (Vector6d() << 1, std::sqrt(1.5), std::sqrt(0.5), 1, 1, 1).finished();
    c.shape = cAxes.cwiseAbs2().cwiseInverse().asDiagonal();
    const WrenchEllipsoid sum = minkowskiSumBound(w, c);
    for (int i = 0; i < 6; ++i)
    {
        const Vector6d extreme = (1.0 + cAxes[i]) * Vector6d::Unit(i);  // the sum's farthest point on axis i
        const double form = extreme.dot(sum.shape * extreme);
        if (i == 1 || i == 2)
            EXPECT_LT(form, 1.0 - 1e-3) << i;  // c_i ≠ β a_i: the bound reaches beyond the sum
        else
            EXPECT_NEAR(form, 1.0, 1e-14) << i;
    }
    EXPECT_NEAR(1.0 / sum.shape(1, 1), 5.0, 1e-13);  // semi-axis² 2 + 3 > (1 + √1.5)² = 4.949
}

TEST(HexapodFile, ReadsTheContactWrenchAsTheBoundOfTheSum)
{
    const Hexapod h = loadHexapodFile(std::string(SINGULARIS_TEST_DATA_DIR) + "/hexacrane-contact.yaml").hexapod;
    // Balls of radii 0.01 (E = 1e4 I) and sqrt(1e-5) (E = 1e5 I): the bound is the ball of radius
    // 0.01 + 0.0031623, E = 5772.15 I.
    const double radius = 0.01 + std::sqrt(1e-5);
    EXPECT_NEAR((h.wrench.shape - Matrix6d::Identity() / (radius * radius)).norm(), 0.0, 1e-8);
    EXPECT_NEAR(h.wrench.shape(0, 0), 5772.15, 0.01);
    EXPECT_NEAR((h.wrench.center - (Vector6d() << 0, 0, -0.6 * 9.81 - 0.5, 0, 0, 0).finished()).norm(), 0.0, 1e-12);
    EXPECT_EQ(h.wrench.frame, WrenchFrame::Com);
}

TEST(WrenchFeasibility, SymmetricPoseSharesTheWeightEquallyAndIsFeasible)
{
    const Hexapod h = loadHexapodFile(kHexacrane).hexapod;
    const Vector6d pose = spherePose(0.55, 0.0);  // above the sphere, platform level
    const WrenchFeasibilityCheck c = checkWrenchFeasibility(h, pose);
    EXPECT_TRUE(c.feasible());
    // Independent statics: six equal tensions f with 6 f u_z = weight.
    const Eigen::Vector3d d = pose.head<3>() + h.platform[0] - h.base[0];
    const double f = 0.6 * 9.81 / (6.0 * std::abs(d.z()) / d.norm());  // the same for every leg
    const double radius = 0.02;  // the ellipsoid of E = 1e4 I changes forces by well under 0.02 N
    for (int i = 0; i < 6; ++i)
    {
        EXPECT_NEAR(c.minForces[i], f, radius);
        EXPECT_NEAR(c.maxForces[i], f, radius);
        EXPECT_LT(c.minForces[i], c.maxForces[i]);
    }
    EXPECT_GT(c.detJ, 0.0);
}

TEST(WrenchFeasibility, MidwayOnTheLatitudeTheCablesCannotHold)  // Sect. 6.4.2
{
    const Hexapod h = loadHexapodFile(kHexacrane).hexapod;
    EXPECT_TRUE(checkWrenchFeasibility(h, spherePose(0.55, M_PI / 2)).feasible());  // q1
    EXPECT_TRUE(checkWrenchFeasibility(h, spherePose(0.55, 0.75)).feasible());      // q2
    EXPECT_TRUE(checkWrenchFeasibility(h, spherePose(2.63, 0.75)).feasible());      // q3
    const WrenchFeasibilityCheck mid = checkWrenchFeasibility(h, spherePose(1.0, 0.75));
    EXPECT_TRUE(mid.lengthsInside);
    EXPECT_FALSE(mid.forcesInside);
}

namespace
{
    struct BadHexapod
    {
        const char *file;
        int line;
        int column;
        const char *expected;
    };

    void PrintTo(const BadHexapod &f, std::ostream *os)
    {
        *os << f.file;
    }
}

class BadHexapodInput : public ::testing::TestWithParam<BadHexapod>
{
};

TEST_P(BadHexapodInput, GivesOneErrorAtTheNodeAtFault)
{
    const std::string path = std::string(SINGULARIS_TEST_DATA_DIR) + "/bad/" + GetParam().file;
    try
    {
        loadHexapodFile(path);
        FAIL() << path << " was accepted";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.line(), GetParam().line) << e.what();
        EXPECT_EQ(e.column(), GetParam().column) << e.what();
        EXPECT_NE(e.message().find(GetParam().expected), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(Files, BadHexapodInput,
                         ::testing::Values(BadHexapod{"hexapod-five-anchors.yaml", 9, 21, "six anchor points"},
                                           BadHexapod{"hexapod-unknown-legs.yaml", 6, 9, "unknown legs"},
                                           BadHexapod{"hexapod-limits-count.yaml", 10, 18, "one pair [lo, hi]"},
                                           BadHexapod{"hexapod-pushing-cable.yaml", 11, 17, "cables only pull"},
                                           BadHexapod{"hexapod-one-leg-pushing.yaml", 11, 57,
                                                      "non-negative tensions in 'force_limits' (leg 4)"},
                                           BadHexapod{"hexapod-one-leg-length-zero.yaml", 10, 31,
                                                      "positive leg lengths in 'length_limits' (leg 2)"},
                                           BadHexapod{"hexapod-shape-not-symmetric.yaml", 12, 52, "symmetric"},
                                           BadHexapod{"hexapod-com-missing.yaml", 12, 11, "needs 'com"},
                                           BadHexapod{"hexapod-unknown-frame.yaml", 12, 66, "unknown wrench frame"},
                                           BadHexapod{"hexapod-unknown-key.yaml", 13, 3, "unknown key 'orientaton'"},
                                           BadHexapod{"hexapod-contact-frame.yaml", 13, 72, "in the frame of 'wrench'"},
                                           BadHexapod{"hexapod-collinear-anchors.yaml", 9, 21,
                                                      "anchors of 'platform_anchors' lie on one line"},
                                           BadHexapod{"hexapod-coincident-anchors.yaml", 8, 17,
                                                      "anchors of 'base_anchors' are one point"},
                                           BadHexapod{"hexapod-constant-pose-name.yaml", 6, 3,
                                                      "constant 'z' has the name of a pose coordinate"}));

TEST(WrenchFeasibility, ExactClassificationAgreesWithTheSampledCheck)  // Fig. 6.7's colours
{
    const Hexapod h = loadHexapodFile(kHexacrane).hexapod;
    double det = 0.0;
    for (const auto &[w1, w2] : {std::pair{0.55, 0.75}, std::pair{1.0, 0.75}, std::pair{2.63, 0.75}, std::pair{0.55, M_PI / 2}})
    {
        const Vector6d pose = spherePose(w1, w2);
        const WrenchFeasibilityCheck c = checkWrenchFeasibility(h, pose);
        const WrenchFeasibilityClass k = classifyPose(h, pose, det);
        EXPECT_EQ(k == WrenchFeasibilityClass::Feasible, c.feasible()) << w1 << " " << w2;
        EXPECT_NEAR(det, c.detJ, 1e-9 * std::abs(det));
    }
    Vector6d far = spherePose(0.55, 0.75);
    far[2] = 0.0;  // far below the base: cables longer than 600 mm
    EXPECT_EQ(classifyPose(h, far, det), WrenchFeasibilityClass::LengthViolated);
    EXPECT_EQ(classifyPose(h, spherePose(1.0, 0.75), det), WrenchFeasibilityClass::ForceViolated);
}
