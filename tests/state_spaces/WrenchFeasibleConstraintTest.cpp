// The navigation manifold (6.13) of the wrench-feasible C-space as an OMPL constraint.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "../planners/PlanningTestUtils.h"
#include "singularis/mechanisms/HexapodFile.h"
#include "singularis/mechanisms/WrenchFeasibility.h"
#include "singularis/solver/Expression.h"
#include "singularis/state_spaces/WrenchFeasibleConstraint.h"

using namespace singularis;
using state_spaces::WrenchFeasibleConstraint;

namespace
{
    mechanisms::Hexapod hexacrane()
    {
        return mechanisms::loadHexapodFile(std::string(SINGULARIS_MODELS_DIR) + "/hexacrane-sphere.yaml").hexapod;
    }

    state_spaces::WrenchFeasibleDomain domain()
    {
        state_spaces::WrenchFeasibleDomain d;
        d.pose = {solver::Interval{-700, 700}, {-700, 700}, {-100, 700}, {0, M_PI}, {-M_PI, M_PI}, {-M_PI, M_PI}};
        d.lengthMargin = 2;
        d.forceMargin = 0.02;
        return d;
    }

    /** Eq. (6.19) with r_c = (0, 0, 306), r_s = 130: pose − c(ω) in variables 0..5 (pose), 6, 7 (ω). */
    state_spaces::PoseConstraints sphere()
    {
        using solver::Expression;
        const Expression x = Expression::variable(0), y = Expression::variable(1), z = Expression::variable(2),
                         phi = Expression::variable(3), theta = Expression::variable(4), sigma = Expression::variable(5),
                         w1 = Expression::variable(6), w2 = Expression::variable(7);
        state_spaces::PoseConstraints p;
        p.parameterNames = {"w1", "w2"};
        p.parameterRanges = {{0.3, 2.9}, {0.0, 1.65}};
        p.equations = {x - 130.0 * cos(w1) * sin(w2), y - 130.0 * sin(w1) * sin(w2), z - (306.0 + 130.0 * cos(w2)),
                       phi - w1, theta - w2, sigma};
        return p;
    }

    mechanisms::Vector6d spherePose(double w1, double w2)
    {
        mechanisms::Vector6d u;
        u << 130 * std::cos(w1) * std::sin(w2), 130 * std::sin(w1) * std::sin(w2), 306 + 130 * std::cos(w2), w1, w2, 0;
        return u;
    }

    /** Largest |analytic − central difference| of F_x, relative to the largest entry of its column. */
    double jacobianError(const WrenchFeasibleConstraint &c, const Eigen::VectorXd &x)
    {
        const int n = static_cast<int>(c.getAmbientDimension()), m = static_cast<int>(c.getCoDimension());
        Eigen::MatrixXd J(m, n);
        c.jacobian(x, J);
        const Eigen::MatrixXd fd = test::numericalJacobian(c, x);
        double worst = 0.0;
        for (int k = 0; k < n; ++k)
        {
            const double e = (J.col(k) - fd.col(k)).lpNorm<Eigen::Infinity>() / std::max(1.0, fd.col(k).lpNorm<Eigen::Infinity>());
            worst = std::max(worst, e);
        }
        return worst;
    }
}

TEST(WrenchFeasibleConstraint, HasTheBooksSizes)  // Sect. 6.2: 84 equations in 90 variables
{
    const WrenchFeasibleConstraint free(hexacrane(), {}, domain());
    EXPECT_EQ(free.getAmbientDimension(), 90u);
    EXPECT_EQ(free.getCoDimension(), 84u);
    EXPECT_EQ(free.getManifoldDimension(), 6u);
    const WrenchFeasibleConstraint onSphere(hexacrane(), sphere(), domain());
    EXPECT_EQ(onSphere.getAmbientDimension(), 92u);
    EXPECT_EQ(onSphere.getManifoldDimension(), 2u);  // (6.19): n = 2
    state_spaces::PoseConstraints slice;
    slice.fixed = {{0, 0.0}, {1, 0.0}, {2, 400.0}, {5, 0.0}};  // (6.14): x, y, z, σ fixed
    EXPECT_EQ(WrenchFeasibleConstraint(hexacrane(), slice, domain()).getManifoldDimension(), 2u);
}

TEST(WrenchFeasibleConstraint, LiftOfAFeasiblePoseLiesOnTheManifold)
{
    const WrenchFeasibleConstraint c(hexacrane(), sphere(), domain());
    Eigen::VectorXd omega(2);
    omega << 0.55, 0.75;
    const auto x = c.lift(spherePose(0.55, 0.75), omega);
    ASSERT_TRUE(x);
    Eigen::VectorXd F(c.getCoDimension());
    c.function(*x, F);
    EXPECT_LT(F.lpNorm<Eigen::Infinity>(), 1e-9);
    EXPECT_TRUE(c.inDomain(*x));
    // The range of f_i over the force ellipsoid, f0_i ± v_ii, matches the sampled forces.
    const mechanisms::WrenchFeasibilityCheck check = mechanisms::checkWrenchFeasibility(hexacrane(), spherePose(0.55, 0.75));
    for (int i = 0; i < 6; ++i)
    {
        const double f0 = (*x)[WrenchFeasibleConstraint::kF0 + i], v = (*x)[WrenchFeasibleConstraint::kV + 7 * i];
        EXPECT_GT(v, 0.0);
        EXPECT_LE(f0 - v, check.minForces[i] + 1e-9);
        EXPECT_GE(f0 + v, check.maxForces[i] - 1e-9);
        EXPECT_NEAR(f0 - v, check.minForces[i], 0.3 * v);  // 500 directions in 6-D come near the extreme
    }
    // det J in the wrench frame has the sign of det J in F1 (det e_k1 = 1).
    EXPECT_GT(c.wrenchJacobian(*x).determinant() * check.detJ, 0.0);
}

TEST(WrenchFeasibleConstraint, TheMirroredBranchOfAForceVectorIsOutsideTheDomain)
{
    // (6.5)–(6.6) also hold for −v_i; with it, (6.11)–(6.12) bound f0_i + |v_ii| and f0_i − |v_ii|,
    // the wrong ends of the force range: such points are on M but must not be in D.
    const mechanisms::Hexapod h = hexacrane();
    const WrenchFeasibleConstraint c(h, sphere(), domain());
    Eigen::VectorXd omega(2);
    omega << 0.55, 0.75;
    auto x = c.lift(spherePose(0.55, 0.75), omega);
    ASSERT_TRUE(x);
    const int i = 2;
    x->segment<6>(WrenchFeasibleConstraint::kV + 6 * i) *= -1.0;
    const double f0 = (*x)[WrenchFeasibleConstraint::kF0 + i], v = (*x)[WrenchFeasibleConstraint::kV + 7 * i];
    (*x)[WrenchFeasibleConstraint::kS + i] = 1.0 / (f0 - v - h.forceLimits[i].lo);
    (*x)[WrenchFeasibleConstraint::kT + i] = 1.0 / (h.forceLimits[i].hi - f0 - v);
    Eigen::VectorXd F(c.getCoDimension());
    c.function(*x, F);
    EXPECT_LT(F.lpNorm<Eigen::Infinity>(), 1e-9);
    EXPECT_LT(v, 0.0);
    EXPECT_FALSE(c.inDomain(*x));
}

TEST(WrenchFeasibleConstraint, NoLiftWhereTheCablesCannotHold)
{
    const WrenchFeasibleConstraint c(hexacrane(), sphere(), domain());
    Eigen::VectorXd omega(2);
    omega << 1.0, 0.75;
    EXPECT_FALSE(c.lift(spherePose(1.0, 0.75), omega));
}

TEST(WrenchFeasibleConstraint, JacobianMatchesCentralDifferencesInEveryWrenchFrame)
{
    for (mechanisms::WrenchFrame frame :
         {mechanisms::WrenchFrame::Base, mechanisms::WrenchFrame::Platform, mechanisms::WrenchFrame::Com})
    {
        mechanisms::Hexapod h = hexacrane();
        h.wrench.frame = frame;
        h.wrench.com = frame == mechanisms::WrenchFrame::Com ? Eigen::Vector3d(10, -5, 30) : Eigen::Vector3d::Zero();
        mechanisms::Matrix6d A = mechanisms::Matrix6d::Random();
        h.wrench.shape = 1e4 * (A * A.transpose() + mechanisms::Matrix6d::Identity());
        state_spaces::PoseConstraints pose = sphere();
        pose.fixed = {{5, 0.0}};
        Eigen::VectorXd omega(2);
        omega << 0.6, 0.3;
        mechanisms::Vector6d u = spherePose(0.6, 0.3);
        u[5] = 0.2;
        // The weight at P at this pose, written in the frame.
        const Eigen::Vector3d p = u.head<3>(), weight(0, 0, -0.6 * 9.81);
        mechanisms::Vector6d w1;
        w1 << weight, p.cross(weight);
        Eigen::Matrix3d Rk;
        Eigen::Vector3d ok;
        h.wrenchFrame(p, mechanisms::tiltTorsion(u[3], u[4], u[5]), Rk, ok);
        h.wrench.center = mechanisms::inverseWrenchTransform(Rk, ok) * w1;
        const WrenchFeasibleConstraint c(h, pose, domain());
        const auto lifted = c.lift(u, omega);
        ASSERT_TRUE(lifted) << static_cast<int>(frame);
        // Off the manifold too: every variable perturbed.
        Eigen::VectorXd x = *lifted;
        for (int k = 0; k < x.size(); ++k)
            x[k] += 1e-3 * std::max(1e-3, std::abs(x[k])) * std::sin(1.0 + k);
        const double onM = jacobianError(c, *lifted), offM = jacobianError(c, x);
        EXPECT_LT(onM, 1e-6) << static_cast<int>(frame);
        EXPECT_LT(offM, 1e-6) << static_cast<int>(frame);
        ::testing::Test::RecordProperty("jacobian_error_frame_" + std::to_string(static_cast<int>(frame)),
                                        [&] { std::ostringstream s; s << std::max(onM, offM); return s.str(); }());
    }
}

TEST(WrenchFeasibleConstraint, ProjectionReturnsToAFeasiblePose)
{
    const WrenchFeasibleConstraint c(hexacrane(), sphere(), domain());
    Eigen::VectorXd omega(2);
    omega << 0.55, 0.75;
    Eigen::VectorXd x = *c.lift(spherePose(0.55, 0.75), omega);
    x[WrenchFeasibleConstraint::kOmega] += 0.05;  // move along the sphere, then project
    x[0] += 3.0;
    ASSERT_TRUE(c.project(x));
    EXPECT_TRUE(c.isSatisfied(x));
    const mechanisms::Vector6d u = WrenchFeasibleConstraint::pose(x);
    EXPECT_NEAR(u[3], x[WrenchFeasibleConstraint::kOmega], 1e-9);
    EXPECT_TRUE(mechanisms::checkWrenchFeasibility(hexacrane(), u).feasible());
}

TEST(WrenchFeasibleConstraint, ProjectionGivesUpWhileItsStopHoldsAndWorksAgainAfter)
{
    WrenchFeasibleConstraint c(hexacrane(), sphere(), domain());
    Eigen::VectorXd omega(2);
    omega << 0.55, 0.75;
    const Eigen::VectorXd onM = *c.lift(spherePose(0.55, 0.75), omega);
    Eigen::VectorXd x = onM;
    x[0] += 3.0;
    int asked = 0;
    c.setProjectionStop([&asked] { return ++asked > 1; });  // one Newton iteration, then stop
    EXPECT_FALSE(c.project(x));
    EXPECT_EQ(asked, 2);
    EXPECT_FALSE(c.isSatisfied(x));
    c.setProjectionStop({});
    EXPECT_TRUE(c.project(x));
    EXPECT_TRUE(c.isSatisfied(x));
    x = onM;
    c.setProjectionStop([] { return true; });
    EXPECT_FALSE(c.project(x)) << "a stopped projection fails even on M";
    EXPECT_EQ(x, onM);
}
