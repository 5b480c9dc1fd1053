// FCL collision queries of a mechanism's solids (issue 7): self-collision, distances, allowed pairs.
#include <gtest/gtest.h>

#include "../mechanisms/TestModels.h"
#include "ThreeRrrSolids.h"
#include "singularis/mechanisms/Geometry.h"
#include "singularis/mechanisms/JointFormulation.h"
#include "singularis/mechanisms/Kinematics.h"
#include "singularis/state_spaces/CollisionModel.h"

using namespace singularis;

namespace
{
    /** three-rrr-obstacle.yaml with every solid in the plane z = 0 (no layers): legs can cross. */
    mechanisms::MechanismFile flatModel()
    {
        mechanisms::MechanismFile file = test::loadModel("three-rrr-obstacle");
        YAML::Node geometry = YAML::Clone(file.root["geometry"]);
        for (auto kv : geometry)
            kv.second[0]["pose"]["xyz"][2] = 0.0;
        file.root["geometry"] = geometry;
        return file;
    }

    state_spaces::CollisionModel model(const mechanisms::MechanismFile &file)
    {
        return state_spaces::CollisionModel(std::dynamic_pointer_cast<const mechanisms::JointFormulation>(file.formulation),
                                            mechanisms::loadGeometry(file));
    }

    /** Leg 1's proximal link L2 crosses leg 2's distal link L6 (working mode (+,-,+)); found by a
        search over platform poses in which every other pair of legs stays 0.15 apart. */
    Eigen::VectorXd crossedLegs(const mechanisms::MechanismFile &file)
    {
        const mechanisms::Configuration c = mechanisms::solveConfiguration(
            *file.formulation, {{"out.x", -0.24427}, {"out.y", 1.50386}, {"out.theta", -1.22647}},
            {{"J1", 0.6752}, {"J2", -2.922}, {"J3", 2.6972}, {"J4", 1.7575}, {"J5", -0.6737}, {"J6", 2.5297},
             {"J7", 2.624}, {"J8", 2.3692}, {"J9", -0.1702}});
        EXPECT_TRUE(c.converged);
        return c.q;
    }
}

TEST(CollisionModel, CrossedLegsCollideInACraftedConfiguration)
{
    const mechanisms::MechanismFile file = flatModel();
    const Eigen::VectorXd q = crossedLegs(file);
    const auto m = model(file);
    const state_spaces::CollisionReport report = m.check(q, true);
    ASSERT_EQ(report.collisions.size(), 1u);
    EXPECT_EQ(report.collisions[0], std::make_pair(std::string("L2"), std::string("L6")));
    EXPECT_TRUE(m.inCollision(q));
    test::ThreeRrrSolids flat;
    flat.layered = false;
    const test::ThreeRrrSolids::Result independent = flat.check(test::namedCoordinates(*file.formulation, q));
    EXPECT_EQ(independent.collisions, std::vector<std::string>{"L2-L6"});
    EXPECT_LT(report.minDistance, 0.0);
}

TEST(CollisionModel, LayersSeparateTheCrossedLegs)
{
    const mechanisms::MechanismFile file = test::loadModel("three-rrr-obstacle");
    const auto m = model(file);
    const Eigen::VectorXd q = crossedLegs(file);
    EXPECT_FALSE(m.inCollision(q));
    const test::ThreeRrrSolids::Result independent = test::ThreeRrrSolids().check(test::namedCoordinates(*file.formulation, q));
    EXPECT_TRUE(independent.collisions.empty());
    EXPECT_GT(m.minDistance(q), 0.0);
    EXPECT_NEAR(m.minDistance(q), independent.minDistance, 1e-6);
}

TEST(CollisionModel, AllowedPairsAreNotChecked)
{
    mechanisms::MechanismFile file = flatModel();
    file.root["allow_collision"] = YAML::Load("[[L6, L2]]");
    const auto m = model(file);
    const Eigen::VectorXd q = crossedLegs(file);
    EXPECT_FALSE(m.inCollision(q));
    EXPECT_TRUE(m.check(q, true).collisions.empty());
    EXPECT_GT(m.minDistance(q), 0.1);  // the other pairs stay 0.15 - 2 * 0.03 apart or more
}

TEST(CollisionModel, DistanceAtTheStartMatchesAnIndependentQuery)
{
    const mechanisms::MechanismFile file = test::loadModel("three-rrr-obstacle");
    const mechanisms::Configuration c = mechanisms::solveConfiguration(
        *file.formulation, {{"out.x", 0.4}, {"out.y", 0.6}, {"out.theta", 0.0}}, file.seed);
    ASSERT_TRUE(c.converged);
    const auto m = model(file);
    const state_spaces::CollisionReport report = m.check(c.q, true);
    const test::ThreeRrrSolids::Result independent = test::ThreeRrrSolids().check(test::namedCoordinates(*file.formulation, c.q));
    EXPECT_TRUE(report.collisions.empty());
    EXPECT_TRUE(independent.collisions.empty());
    EXPECT_GT(report.minDistance, 0.0);
    EXPECT_NEAR(report.minDistance, independent.minDistance, 1e-6);
}
