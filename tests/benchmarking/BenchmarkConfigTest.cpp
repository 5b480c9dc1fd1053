#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "singularis/benchmarking/BenchmarkConfig.h"
#include "singularis/benchmarking/Experiment.h"
#include "singularis/mechanisms/InputError.h"

using namespace singularis;

namespace
{
    /** A config in the test's temporary folder, whose world is the bundled sinusoid problem. */
    std::string write(const std::string &name, const std::string &text)
    {
        const std::string path = testing::TempDir() + "/" + std::to_string(getpid()) + "_" + name;
        std::ofstream(path) << text;
        return path;
    }

    const std::string kWorld = std::string(SINGULARIS_MODELS_DIR) + "/sinusoid-plan.yaml";

    const std::string kCfg = "[problem]\nname = sine\nworld = " + kWorld +
                             "\nstart.q3 = -0.4\nstatespace = atlas, projected\n"
                             "[benchmark]\ntime_limit = 1.5\nrun_count = 2\nsave_paths = shortest\nsimplify = false\n"
                             "[planner]\natlas_astar=\nrrtconnect=\nrrtconnect.range = 0.5\nrrtconnect.name = short_rrtc\n"
                             "RRTConnect=\nKPIECE1.range=0.7\n";

    const std::string kYaml = "problem:\n  name: sine\n  world: " + kWorld +
                              "\n  start: {q3: -0.4}\n  statespace: [atlas, projected]\n"
                              "benchmark: {time_limit: 1.5, run_count: 2, save_paths: shortest, simplify: false}\n"
                              "planner:\n  - atlas_astar\n  - rrtconnect: {range: 0.5, name: short_rrtc}\n"
                              "  - RRTConnect\n  - KPIECE1: {range: 0.7}\n";

    void expectError(const std::string &text, const std::string &extension, int line, const std::string &what)
    {
        const std::string path = write("bad" + extension, text);
        try
        {
            const auto registry = plugins::builtinPlugins();
            benchmarking::makeExperiments(benchmarking::loadBenchmarkConfig(path, registry), registry);
            ADD_FAILURE() << text;
        }
        catch (const mechanisms::InputError &e)
        {
            EXPECT_EQ(e.file(), path) << e.what();
            EXPECT_EQ(e.line(), line) << e.what();
            EXPECT_NE(e.message().find(what), std::string::npos) << e.what();
        }
    }
}

TEST(BenchmarkConfig, ReadsTheOmplAppFormAndItsYamlTwinAlike)
{
    const auto registry = plugins::builtinPlugins();
    for (const auto &[name, text] : {std::make_pair("a.cfg", kCfg), std::make_pair("a.yaml", kYaml)})
    {
        const auto c = benchmarking::loadBenchmarkConfig(write(name, text), registry);
        EXPECT_EQ(c.name, "sine");
        EXPECT_EQ(c.world, kWorld);
        ASSERT_EQ(c.overrides.start.size(), 1u);
        EXPECT_EQ(c.overrides.start[0].name, "q3");
        EXPECT_DOUBLE_EQ(c.overrides.start[0].value, -0.4);
        EXPECT_EQ(c.spaces, (std::vector<std::string>{"atlas", "projected"}));
        EXPECT_DOUBLE_EQ(c.timeLimit, 1.5);
        EXPECT_EQ(c.runCount, 2u);
        EXPECT_EQ(c.savePaths, benchmarking::SavePaths::Shortest);
        EXPECT_FALSE(c.simplify);
        EXPECT_EQ(c.output, "sine.log");
        // Lowercase names map to the registry's; a parameter line without an instance declares one.
        ASSERT_EQ(c.planners.size(), 4u);
        EXPECT_EQ(c.planners[0].planner, "atlas_astar");
        EXPECT_EQ(c.planners[1].planner, "RRTConnect");
        EXPECT_EQ(c.planners[1].label, "short_rrtc");
        ASSERT_EQ(c.planners[1].parameters.size(), 1u);
        EXPECT_EQ(c.planners[1].parameters[0].value, "0.5");
        EXPECT_EQ(c.planners[2].planner, "RRTConnect");
        EXPECT_TRUE(c.planners[2].parameters.empty());
        EXPECT_EQ(c.planners[3].planner, "KPIECE1");
    }
}

TEST(BenchmarkConfig, BuildsOneExperimentPerSpaceWithTheAtlasPlannersOnProjected)
{
    const auto registry = plugins::builtinPlugins();
    auto experiments = benchmarking::makeExperiments(benchmarking::loadBenchmarkConfig(write("b.cfg", kCfg), registry), registry);
    ASSERT_EQ(experiments.size(), 2u);
    EXPECT_EQ(experiments[0].name, "sine@projected");  // atlas_astar comes first
    EXPECT_EQ(experiments[1].name, "sine@atlas");
    EXPECT_EQ(experiments[0].planners.size(), 4u);    // atlas_astar and the three OMPL planners
    EXPECT_EQ(experiments[1].planners.size(), 3u);
    EXPECT_EQ(experiments[1].planners[0]->getName(), "short_rrtc");
    EXPECT_EQ(experiments[1].planners[0]->params().getParam("range")->getValue(), "0.5");
    // The override moved the start: q3 = -0.4 and q1 completed by Newton onto the surface.
    EXPECT_NEAR(experiments[0].problem->startConfiguration[2], -0.4, 1e-12);
}

TEST(BenchmarkConfig, BadConfigsNameTheFileAndLineBeforeAnyRun)
{
    const std::string head = "[problem]\nworld = " + kWorld + "\n[planner]\n";
    expectError(head + "rrtconect=\n", ".cfg", 4, "unknown planner 'rrtconect'");
    expectError(head + "rrtconnect=\nrrtconnect.rnage=0.3\n", ".cfg", 5, "has no parameter 'rnage'");
    expectError(head + "rrtconnect=\nrrtconnect.range=abc\n", ".cfg", 5, "rejects 'abc'");
    expectError("[problem]\nworld = missing.yaml\n[planner]\nrrt=\n", ".cfg", 2, "does not exist");
    expectError("[problem]\nworld =\n[planner]\nrrt=\n", ".cfg", 2, "the name of the YAML problem file");
    expectError("[problem]\nworld = " + kWorld + "\nstart.q9 = 1\n[planner]\nrrt=\n", ".cfg", 3, "'q9' is not a named coordinate");
    expectError("[problem]\nworld = " + kWorld + "\nstatespace = warp\n[planner]\nrrt=\n", ".cfg", 3, "unknown state space 'warp'");
    expectError("[benchmark]\nrun_count = 0\n", ".cfg", 2, "an integer of at least 1");
    expectError("[benchmark]\nsave_paths = some\n", ".cfg", 2, "none, all or shortest");
    expectError("[benchmark]\ntime_limit = 1\ntime_limit = 2\n", ".cfg", 3, "given twice");
    expectError("[problems]\nname = a\n", ".cfg", 2, "unknown section [problems]");
    expectError("[problem]\nworld = " + kWorld + "\n", ".cfg", 0, "at least one planner");
    expectError("problem:\n  world: " + kWorld + "\nplanner:\n  - rrtconnect: {rnage: 0.3}\n", ".yaml", 4,
                "has no parameter 'rnage'");
    expectError("problem:\n  world: " + kWorld + "\nplanner:\n  - est\n  - rrtconect\n", ".yaml", 5,
                "unknown planner 'rrtconect'");
}

TEST(BenchmarkConfig, BundledConfigsEqualTheirYamlTwins)
{
    const auto registry = plugins::builtinPlugins();
    int configs = 0;
    for (const auto &entry : std::filesystem::directory_iterator(SINGULARIS_CONFIGS_DIR))
    {
        if (entry.path().extension() != ".cfg")
            continue;
        ++configs;
        const auto cfg = benchmarking::loadBenchmarkConfig(entry.path().string(), registry);
        const auto yaml = benchmarking::loadBenchmarkConfig(std::filesystem::path(entry.path()).replace_extension(".yaml").string(), registry);
        EXPECT_EQ(cfg.name, yaml.name);
        EXPECT_EQ(cfg.world, yaml.world);
        EXPECT_EQ(cfg.spaces, (std::vector<std::string>{"atlas", "projected"}));
        EXPECT_EQ(cfg.spaces, yaml.spaces);
        EXPECT_EQ(cfg.timeLimit, yaml.timeLimit);
        EXPECT_EQ(cfg.runCount, yaml.runCount);
        EXPECT_EQ(cfg.output, yaml.output);
        EXPECT_FALSE(cfg.simplify);  // the planners' own paths are compared
        EXPECT_EQ(cfg.simplify, yaml.simplify);
        std::vector<std::string> a, b;
        for (const auto &p : cfg.planners)
            a.push_back(p.planner);
        for (const auto &p : yaml.planners)
            b.push_back(p.planner);
        EXPECT_EQ(a, (std::vector<std::string>{"atlas_astar", "atlas_gbf", "RRTConnect", "RRT", "KPIECE1", "PRM", "BITstar"}));
        EXPECT_EQ(a, b);
    }
    EXPECT_EQ(configs, 4);  // the ch. 5 case studies
}
