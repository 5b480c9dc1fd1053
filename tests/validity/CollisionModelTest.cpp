// FCL collision queries of a mechanism's solids (issue 7): self-collision, distances, allowed pairs.
#include <fstream>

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

TEST(CollisionModel, AMeshCollidesAndMeasuresDistanceAsThePrimitiveItTriangulates)
{
    // The post as a box primitive, then as a unit-cube mesh scaled to the same box, moved over a
    // grid around the mechanism at its start configuration: the same verdict at every position,
    // and the same clearance where both are free (to the tolerance of FCL's GJK between primitives, about 1e-5).
    const std::string cube = testing::TempDir() + "/collision_test_cube.obj";
    std::ofstream(cube) << "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
                           "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
                           "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
    mechanisms::MechanismFile file = test::loadModel("three-rrr-obstacle");
    const mechanisms::Configuration c = mechanisms::solveConfiguration(
        *file.formulation, {{"out.x", 0.4}, {"out.y", 0.6}, {"out.theta", 0.0}}, file.seed);
    ASSERT_TRUE(c.converged);
    int colliding = 0, free = 0;
    for (double x = -0.4; x <= 2.4; x += 0.2)
        for (double y = -0.4; y <= 2.4; y += 0.2)
        {
            const std::string at = "pose: {xyz: [" + std::to_string(x) + ", " + std::to_string(y) + ", 0]}";
            file.root["world"] = YAML::Load("{obstacles: [{name: post, shape: box, size: [0.16, 0.16, 1.0], " + at + "}]}");
            const auto primitive = model(file);
            file.root["world"] = YAML::Load("{obstacles: [{name: post, shape: mesh, file: " + cube +
                                            ", scale: [0.16, 0.16, 1.0], " + at + "}]}");
            const auto mesh = model(file);
            const bool hit = primitive.inCollision(c.q);
            ASSERT_EQ(mesh.inCollision(c.q), hit) << "post at " << x << ", " << y;
            EXPECT_EQ(mesh.check(c.q, false).collisions, primitive.check(c.q, false).collisions);
            if (hit)
            {
                ++colliding;
                EXPECT_LE(mesh.minDistance(c.q), 0.0);
            }
            else
            {
                ++free;
                EXPECT_NEAR(mesh.minDistance(c.q), primitive.minDistance(c.q), 5e-5) << "post at " << x << ", " << y;
            }
        }
    EXPECT_GT(colliding, 5);
    EXPECT_GT(free, 50);
}
