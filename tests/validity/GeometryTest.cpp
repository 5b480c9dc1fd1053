// The geometry sections of a mechanism file: shapes, poses, obstacles, ignored pairs, bad input.
#include <fstream>

#include <gtest/gtest.h>

#include "singularis/mechanisms/Geometry.h"
#include "singularis/mechanisms/InputError.h"

using namespace singularis;

namespace
{
    const char *kTwoBars = R"(name: two-bars
kind: planar
links: [ground, a, b]
joints:
  - {name: J1, type: revolute, between: [ground, a], at: {ground: [0, 0], a: [0, 0]}}
  - {name: J2, type: revolute, between: [a, b], at: {a: [1, 0], b: [0, 0]}}
seed: {J1: 0, J2: 0}
)";

    /** Loads the two-bar file followed by `sections`; returns the geometry. */
    mechanisms::MechanismGeometry load(const std::string &sections)
    {
        // One file per test: ctest runs the tests of this file as parallel processes.
        const std::string path = testing::TempDir() + "/geometry_test_" +
                                 testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
        std::ofstream(path) << kTwoBars << sections;
        return mechanisms::loadGeometry(mechanisms::loadMechanismFile(path));
    }

    /** The line and column of the InputError that loading `sections` throws. */
    std::pair<int, int> errorAt(const std::string &sections)
    {
        try
        {
            load(sections);
        }
        catch (const mechanisms::InputError &e)
        {
            EXPECT_NE(e.file().find("geometry_test_"), std::string::npos);
            return {e.line(), e.column()};
        }
        ADD_FAILURE() << "no InputError for:\n" << sections;
        return {0, 0};
    }
}

TEST(Geometry, ReadsShapesPosesObstaclesAndIgnoredPairs)
{
    const mechanisms::MechanismGeometry g =
        load("geometry:\n"
             "  a: [{shape: box, size: [1.0, 0.1, 0.1], pose: {xyz: [0.5, 0], rpy: [0, 0, pi/2]}}]\n"
             "  b: [{shape: capsule, radius: 0.05, length: 1}, {shape: sphere, radius: 0.2}]\n"
             "world:\n"
             "  obstacles:\n"
             "    - {name: post, shape: cylinder, radius: 0.15, length: 1.0, pose: {xyz: [0.3, 1.3, 0]}}\n"
             "allow_collision: [[b, ground]]\n");
    ASSERT_EQ(g.links.size(), 3u);
    ASSERT_EQ(g.links[1].size(), 1u);
    EXPECT_EQ(g.links[1][0].type, mechanisms::Shape::Type::Box);
    EXPECT_DOUBLE_EQ(g.links[1][0].size[0], 1.0);
    EXPECT_NEAR((g.links[1][0].pose.translation() - Eigen::Vector3d(0.5, 0, 0)).norm(), 0.0, 1e-15);
    // rpy = (0, 0, pi/2): the local x axis along F's y axis.
    EXPECT_NEAR((g.links[1][0].pose.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
    ASSERT_EQ(g.links[2].size(), 2u);
    EXPECT_EQ(g.links[2][1].type, mechanisms::Shape::Type::Sphere);
    ASSERT_EQ(g.obstacles.size(), 1u);
    EXPECT_EQ(g.obstacles[0].name, "post");
    EXPECT_DOUBLE_EQ(g.obstacles[0].shape.pose.translation()[1], 1.3);
    EXPECT_TRUE(g.ignores(0, 1));  // adjacent through J1
    EXPECT_TRUE(g.ignores(2, 1));  // adjacent through J2
    EXPECT_TRUE(g.ignores(0, 2));  // allowed
    EXPECT_FALSE(g.empty());
}

TEST(Geometry, ReadsAScaledMeshRelativeToTheFile)
{
    std::ofstream(testing::TempDir() + "/geometry_test_square.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    const mechanisms::MechanismGeometry g =
        load("geometry:\n  a: [{shape: mesh, file: geometry_test_square.obj, scale: [2, 3, 1]}]\n");
    ASSERT_EQ(g.links[1].size(), 1u);
    const mechanisms::Shape &s = g.links[1][0];
    ASSERT_EQ(s.type, mechanisms::Shape::Type::Mesh);
    ASSERT_NE(s.mesh, nullptr);
    EXPECT_EQ(s.mesh->triangles.size(), 2u);  // the quad, triangulated
    ASSERT_EQ(s.mesh->vertices.size(), 4u);
    Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1.0);
    for (const Eigen::Vector3d &v : s.mesh->vertices)
        hi = hi.cwiseMax(v);
    EXPECT_NEAR((hi - Eigen::Vector3d(2, 3, 0)).norm(), 0.0, 1e-12);
    EXPECT_EQ(errorAt("geometry:\n  a: [{shape: mesh, file: geometry_test_square.obj, scale: [2, 0, 1]}]\n"),
              std::make_pair(9, 60));
}

TEST(Geometry, NonAdjacentPairsAreChecked)
{
    const mechanisms::MechanismGeometry g = load("geometry:\n  b: [{shape: sphere, radius: 0.2}]\n");
    EXPECT_FALSE(g.ignores(0, 2));
}

TEST(Geometry, BadInputNamesLineAndColumn)
{
    EXPECT_EQ(errorAt("geometry:\n  a: [{shape: cone, radius: 1}]\n"), std::make_pair(9, 15));
    EXPECT_EQ(errorAt("geometry:\n  a: [{shape: sphere, radius: -1}]\n"), std::make_pair(9, 31));
    EXPECT_EQ(errorAt("geometry:\n  a: [{shape: box, size: [1, 0, 1]}]\n"), std::make_pair(9, 26));
    EXPECT_EQ(errorAt("geometry:\n  c: [{shape: sphere, radius: 1}]\n"), std::make_pair(9, 3));
    EXPECT_EQ(errorAt("geometry:\n  a: [{shape: sphere, radius: 1, size: 2}]\n"), std::make_pair(9, 34));
    EXPECT_EQ(errorAt("geometry:\n  a: [{shape: sphere, radius: 1, pose: {xyz: [1]}}]\n"), std::make_pair(9, 46));
    EXPECT_EQ(errorAt("allow_collision: [[a, nowhere]]\n"), std::make_pair(8, 23));
    EXPECT_EQ(errorAt("allow_collision: [[a, a]]\n"), std::make_pair(8, 19));
    EXPECT_EQ(errorAt("world: {obstacles: [{name: a, shape: sphere, radius: 1}]}\n"), std::make_pair(8, 28));
    EXPECT_EQ(errorAt("world: {walls: []}\n"), std::make_pair(8, 9));
    EXPECT_EQ(errorAt("geometry:\n  a: [{shape: mesh, file: no-such-mesh.stl}]\n"), std::make_pair(9, 27));
}
