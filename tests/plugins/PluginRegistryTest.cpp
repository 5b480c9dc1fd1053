#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/constraint/AtlasStateSpace.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>
#include <ompl/base/spaces/constraint/TangentBundleStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include "singularis/plugins/PluginRegistry.h"

using singularis::plugins::PluginRegistry;
using singularis::plugins::Registry;

TEST(Registry, FindsFactoriesByNameAndNamesTheKnownOnesOnError)
{
    Registry<std::function<int()>> r("widget");
    r.add("one", [] { return 1; }, "the first");
    r.add("two", [] { return 2; });
    EXPECT_TRUE(r.has("one"));
    EXPECT_FALSE(r.has("three"));
    EXPECT_EQ(r.get("two")(), 2);
    EXPECT_EQ(r.description("one"), "the first");
    EXPECT_EQ(r.names(), (std::vector<std::string>{"one", "two"}));
    EXPECT_THROW(r.add("one", [] { return 3; }), std::invalid_argument);
    try
    {
        r.get("three");
        FAIL();
    }
    catch (const std::out_of_range &e)
    {
        EXPECT_STREQ(e.what(), "unknown widget 'three' (known: one, two)");
    }
}

TEST(PluginRegistry, ReportsAMissingPluginDirectory)
{
    PluginRegistry registry;
    EXPECT_THROW(registry.loadPluginPath(std::string("/nonexistent/plugins:") + SINGULARIS_EXAMPLE_PLUGIN_DIR),
                 std::runtime_error);
}

TEST(PluginRegistry, ExternalPlannerSolvesAQuery)
{
    ompl::RNG::setSeed(3);
    PluginRegistry registry;
    registry.loadPlugins(SINGULARIS_EXAMPLE_PLUGIN_DIR);
    ASSERT_TRUE(registry.planners().has("example_trrt"));

    // A real query: the unit square with a wall x = 0.5 except for a gap at the top.
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    ompl::geometric::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ompl::base::State *s) {
        const auto *v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        return std::abs(v[0] - 0.5) > 0.02 || v[1] > 0.8;
    });
    ompl::base::ScopedState<> start(space), goal(space);
    start[0] = 0.1;
    start[1] = 0.1;
    goal[0] = 0.9;
    goal[1] = 0.1;
    ss.setStartAndGoalStates(start, goal);
    ss.setPlanner(registry.planners().get("example_trrt")(ss.getSpaceInformation()));
    ss.getSpaceInformation()->setStateValidityCheckingResolution(0.005);
    ASSERT_EQ(ss.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    auto path = ss.getSolutionPath();
    path.interpolate(200);
    bool wentOverTheWall = false;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const auto *v = path.getState(i)->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        EXPECT_TRUE(std::abs(v[0] - 0.5) > 0.02 || v[1] > 0.8);
        wentOverTheWall = wentOverTheWall || v[1] > 0.8;
    }
    EXPECT_TRUE(wentOverTheWall);
    EXPECT_TRUE(path.check());
}

TEST(PluginRegistry, ReportsLibrariesThatAreNotPlugins)
{
    const auto dir = std::filesystem::temp_directory_path() / ("singularis-not-a-plugin-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    {
        std::ofstream(dir / "libbroken.so") << "not an ELF file";
    }
    PluginRegistry registry;
    try
    {
        registry.loadPlugins(dir.string());
        FAIL() << "a broken library must be reported";
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_NE(std::string(e.what()).find("libbroken.so"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}

TEST(PluginRegistry, StateSpaceKindsBuildTheirOmplSpaces)
{
    namespace ob = ompl::base;
    const PluginRegistry registry = singularis::plugins::builtinPlugins();
    EXPECT_EQ(registry.spaces().names(), (std::vector<std::string>{"atlas", "projected", "tangent_bundle"}));
    const auto problem = singularis::planners::loadPlanningProblem(std::string(SINGULARIS_MODELS_DIR) + "/sinusoid-plan.yaml");
    const auto atlas = registry.spaces().get("atlas")(problem);
    const auto projected = registry.spaces().get("projected")(problem);
    const auto tangent = registry.spaces().get("tangent_bundle")(problem);
    EXPECT_TRUE(std::dynamic_pointer_cast<ob::AtlasStateSpace>(atlas.setup->getStateSpace()));
    EXPECT_TRUE(std::dynamic_pointer_cast<ob::ProjectedStateSpace>(projected.setup->getStateSpace()));
    EXPECT_TRUE(std::dynamic_pointer_cast<ob::TangentBundleStateSpace>(tangent.setup->getStateSpace()));
    for (const auto *c : {&atlas, &projected, &tangent})
        EXPECT_EQ(c->start.size(), 4);  // q1, q2, q3 and b
}
