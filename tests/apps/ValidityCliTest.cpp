// `singularis validity`: the file's validity checkers at one configuration, as JSON.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliRunner.h"

namespace
{
    const std::string kObstacle = std::string(SINGULARIS_MODELS_DIR) + "/three-rrr-obstacle.yaml";
}

TEST(ValidityCli, StartOfTheObstacleProblemIsValid)
{
    const auto r = singularis::test::runCli("validity " + kObstacle + " --coords out.x=0.4,out.y=0.6,out.theta=0");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["valid"].get<bool>());
    EXPECT_TRUE(j["checkers"]["fcl"].get<bool>());
    EXPECT_TRUE(j["checkers"]["domain"].get<bool>());
    EXPECT_TRUE(j["collisions"].empty());
    EXPECT_GT(j["min_distance"].get<double>(), 0.0);
    EXPECT_NEAR(j["coordinates"]["out.x"].get<double>(), 0.4, 1e-9);
}

TEST(ValidityCli, CrossedLegsAreReported)
{
    // The bundled file without its layers, so that legs in one plane can cross.
    std::string text = singularis::test::readText(kObstacle);
    for (const std::string layer : {", 0.1]", ", 0.2]", ", 0.3]", ", 0.4]"})
        text.replace(text.find(layer), layer.size(), ", 0]");
    const std::string flat = testing::TempDir() + "/validity_flat.yaml";
    std::ofstream(flat) << text;
    // Only the platform pose is given; Newton completes the joints from --seed (working mode (+,-,+)).
    const auto r = singularis::test::runCli(
        "validity " + flat + " --coords out.x=-0.24427,out.y=1.50386,out.theta=-1.22647 "
        "--seed J1=0.6752,J2=-2.922,J3=2.6972,J4=1.7575,J5=-0.6737,J6=2.5297,J7=2.624,J8=2.3692,J9=-0.1702");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["valid"].get<bool>());
    EXPECT_FALSE(j["checkers"]["fcl"].get<bool>());
    EXPECT_EQ(j["collisions"], nlohmann::json::parse(R"([["L2", "L6"]])"));
    EXPECT_LT(j["min_distance"].get<double>(), 0.0);
}

TEST(ValidityCli, BadValidityEntryGivesFileLineColumn)
{
    const std::string path = testing::TempDir() + "/validity_bad.yaml";
    std::string text = singularis::test::readText(kObstacle);
    const std::string from = "validity: [fcl]";
    ASSERT_NE(text.find(from), std::string::npos);
    text.replace(text.find(from), from.size(), "validity: [fcl, {singularity_boxes: {margin: 0.1}}]");
    std::ofstream(path) << text;
    const auto r = singularis::test::runCli("validity " + path + " --coords out.x=0.4,out.y=0.6,out.theta=0");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("validity_bad.yaml:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("exactly one of 'file'"), std::string::npos) << r.err;
}

TEST(ValidityCli, UnknownCheckerIsRejected)
{
    const std::string path = testing::TempDir() + "/validity_unknown.yaml";
    std::string text = singularis::test::readText(kObstacle);
    text.replace(text.find("validity: [fcl]"), 15, "validity: [fcl, bumpers]");
    std::ofstream(path) << text;
    const auto r = singularis::test::runCli("validity " + path);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("unknown validity checker 'bumpers'"), std::string::npos) << r.err;
}

TEST(ValidityCli, CheckValidatesTheCheckersOfAFileWithoutAPlanningSection)
{
    // The four-bar has no `planning:`; its `validity:` list is still built by `check`, as `validity` builds it.
    const std::string path = testing::TempDir() + "/four-bar-bumpers.yaml";
    const std::string text = singularis::test::readText(std::string(SINGULARIS_MODELS_DIR) + "/four-bar.yaml");
    ASSERT_EQ(text.find("planning:"), std::string::npos);
    std::ofstream(path) << text << "validity: [bumpers]\n";
    const auto r = singularis::test::runCli("check " + path);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.err.find("four-bar-bumpers.yaml:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unknown validity checker 'bumpers'"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("status: ok"), std::string::npos) << r.out;
}
