// End-to-end tests of `singularis plan` (book ch. 5).
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../mechanisms/TestModels.h"
#include "CliRunner.h"

using singularis::test::CliRun;
using singularis::test::readText;
using singularis::test::runCli;

namespace
{
    /** A scratch directory of this process (ctest runs the tests in parallel processes). */
    std::string scratch(const std::string &name)
    {
        const std::filesystem::path dir =
            std::filesystem::path(testing::TempDir()) / ("singularis_plan_" + std::to_string(getpid()));
        std::filesystem::create_directories(dir);
        return (dir / name).string();
    }

    /** The file `source` with text replacements (the first occurrence of each `from`, which must be
        there), written to the scratch directory as `name`. */
    std::string modelVariant(const std::string &source, const std::string &name,
                             const std::vector<std::pair<std::string, std::string>> &replacements)
    {
        std::string text = readText(source);
        for (const auto &[from, to] : replacements)
        {
            const auto at = text.find(from);
            EXPECT_NE(at, std::string::npos) << from;
            if (at != std::string::npos)
                text.replace(at, from.size(), to);
        }
        const std::string file = scratch(name);
        std::ofstream(file) << text;
        return file;
    }

    /** A copy of the INRIA hand with small charts (r = 2, epsilon = 1; the file has 10 and 5),
        whose 6-D A* grows for minutes, and `extra` lines after its time limit. */
    std::string inriaWithSmallCharts(const std::string &name, const std::string &extra = "")
    {
        return modelVariant(singularis::test::modelPath("inria-left-hand"), name,
                            {{"  r: 10\n  epsilon: 5\n", "  r: 2\n  epsilon: 1\n"},
                             {"  time_limit: 60\n", "  time_limit: 60\n" + extra}});
    }

    nlohmann::json readJson(const std::string &path)
    {
        std::ifstream in(path);
        return nlohmann::json::parse(in);
    }

    /** sinusoid-plan.yaml with one text replacement, written to the scratch directory. */
    std::string sinusoidVariant(const std::string &name, const std::string &from, const std::string &to)
    {
        return modelVariant(singularis::test::modelPath("sinusoid-plan"), name + ".yaml", {{from, to}});
    }
}

TEST(PlanCli, SinusoidPathIsWrittenWithNamedCoordinatesAndDeterminants)  // Sect. 5.4
{
    const std::string out = scratch("sinusoid.json"), svg = scratch("sinusoid.svg");
    const CliRun r = runCli("plan " + singularis::test::modelPath("sinusoid-plan") + " --out " + out + " --svg " + svg);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("charts"), std::string::npos) << "progress on stderr";
    const nlohmann::json j = readJson(out);
    EXPECT_EQ(j["status"], "solved");
    ASSERT_GT(j["states"].size(), 10u);
    ASSERT_EQ(j["det_Ly"].size(), j["states"].size());
    const double sign = j["det_Ly"][0].get<double>() > 0 ? 1.0 : -1.0;
    for (std::size_t k = 0; k < j["states"].size(); ++k)
    {
        const auto &s = j["states"][k];
        const double q1 = s["q1"], q2 = s["q2"], q3 = s["q3"], b = s["b"];
        // An independent evaluation of Φ and det Φ_y (Sect. 5.4) at every state.
        EXPECT_LT(std::abs(q1 - 0.5 * std::cos(0.25 * (q2 * q2 + q3 * q3))), 1e-8);
        const double det = 2 * 0.5 * 0.25 * q3 * std::sin(0.25 * (q2 * q2 + q3 * q3));
        EXPECT_NEAR(j["det_Ly"][k].get<double>(), det, 1e-9);
        EXPECT_GT(sign * det, 1.0 / 12.0 - 1e-9);
        EXPECT_NEAR(b * det, 1.0, 1e-8);
    }
    EXPECT_NEAR(j["states"][0]["q2"].get<double>(), -4.325, 1e-9);
    EXPECT_NEAR(j["states"].back()["q2"].get<double>(), 4.325, 1e-9);
    EXPECT_LT(j["residual_max"].get<double>(), 1e-8);
    EXPECT_GT(j["length"].get<double>(), 8.65);  // longer than the straight chord in (q2, q3)
    EXPECT_GT(j["charts"].get<int>(), 10);
    EXPECT_GE(j["time_s"].get<double>(), 0.0);
    // The search of Algorithm 5.1 is part of the whole solve(), which is part of OMPL's time.
    EXPECT_GT(j["search_time_s"].get<double>(), 0.0);
    EXPECT_LT(j["search_time_s"].get<double>(), j["solve_time_s"].get<double>());
    EXPECT_LE(j["solve_time_s"].get<double>(), j["time_s"].get<double>());
    EXPECT_EQ(j["det_Ly_sign_changes"], 0);
    const std::string picture = readText(svg);
    EXPECT_EQ(picture.rfind("<svg", 0), 0u);
    EXPECT_NE(picture.find("<polyline"), std::string::npos);
    EXPECT_NE(picture.find("<polygon"), std::string::npos);
    for (const auto &entry : std::filesystem::directory_iterator(std::filesystem::path(out).parent_path()))
        EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << "left behind: " << entry.path();
}

TEST(PlanCli, WithoutAvoidanceThePathCrossesTheSingularityLocus)  // Sect. 5.4
{
    const std::string problem = sinusoidVariant("cspace", "  avoid: forward\n  b_max: 12\n", "  avoid: none\n");
    const std::string out = scratch("cspace.json");
    const CliRun r = runCli("plan " + problem + " --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = readJson(out);
    EXPECT_EQ(j["status"], "solved");
    EXPECT_GE(j["det_Ly_sign_changes"].get<int>(), 2);
    EXPECT_FALSE(j["states"][0].contains("b"));
}

TEST(PlanCli, OmplPlannersRunThroughTheRegistry)
{
    for (const std::string space : {"atlas", "projected"})
    {
        const std::string problem = sinusoidVariant("ompl_" + space, "  plot:", "  space: " + space + "\n  plot:");
        const std::string out = scratch("ompl_" + space + ".json");
        const CliRun r = runCli("plan " + problem + " --planner ompl:RRTConnect --seed 7 --time-limit 20 --out " + out);
        ASSERT_EQ(r.status, 0) << r.err;
        const nlohmann::json j = readJson(out);
        EXPECT_EQ(j["status"], "solved") << space;
        EXPECT_TRUE(j["search_time_s"].is_null() && j["solve_time_s"].is_null()) << space;  // atlas planners only
        EXPECT_LT(j["residual_max"].get<double>(), 1e-8) << space;
        EXPECT_EQ(j["det_Ly_sign_changes"], 0) << space;
        EXPECT_EQ(j["planner"], "ompl:RRTConnect");
    }
}

TEST(PlanCli, DisconnectedQueryReportsNoPathWithExitZero)  // Algorithm 5.1, line 35
{
    const std::string out = scratch("disconnected.json");
    const CliRun r = runCli("plan " + singularis::test::modelPath("three-rrr-disconnected") + " --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = readJson(out);
    EXPECT_EQ(j["status"], "no_path");
    EXPECT_TRUE(j["stopped_by"].is_null());
    EXPECT_TRUE(j["failure"].is_null());
    EXPECT_TRUE(j["states"].empty());
    EXPECT_GT(j["charts"].get<int>(), 1000);
    // Progress every 1000 charts, the atlas's memory last.
    EXPECT_NE(r.err.find("plan: 1002 charts, "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(" MB\n", r.err.find("plan: 1002 charts, ")), std::string::npos) << r.err;
    // No path, so no sign was seen: null like the length, not 0.
    EXPECT_TRUE(j["det_Ly_sign_changes"].is_null());
    EXPECT_TRUE(j["det_Lz_sign_changes"].is_null());
    EXPECT_TRUE(j["length"].is_null());
}

TEST(PlanCli, BothDeterminantsAndTheirSignChangesAreReported)
{
    // The 3-RRR has outputs: det L_z is reported with det L_y, and so are its sign changes. Two
    // legs change working mode (Fig. 5.13), across inverse singularities.
    const std::string out = scratch("three-rrr.json");
    const CliRun r = runCli("plan " + singularis::test::modelPath("three-rrr-mode-change") + " --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = readJson(out);
    ASSERT_EQ(j["det_Lz"].size(), j["states"].size());
    int changes = 0;
    for (std::size_t k = 1; k < j["det_Lz"].size(); ++k)
        changes += j["det_Lz"][k].get<double>() * j["det_Lz"][k - 1].get<double>() < 0.0;
    EXPECT_GE(changes, 2);
    EXPECT_EQ(j["det_Lz_sign_changes"].get<int>(), changes);
    EXPECT_EQ(j["det_Ly_sign_changes"].get<int>(), 0);
}

TEST(PlanCli, APlottedAngleThatWrapsAtPiBreaksThePathInsteadOfCrossingThePlot)
{
    // The four-bar's crank from A = 2.8 to A = -2.8 the short way, through pi: A is reported in
    // (-pi, pi], so the plotted path jumps from about pi to about -pi once.
    std::string text = readText(std::string(SINGULARIS_TEST_DATA_DIR) + "/four-bar-plan.yaml");
    for (const auto &[from, to] : {std::pair<std::string, std::string>{"start: {A: 1.0472}", "start: {A: 2.8}"},
                                   {"goal: {A: 2.5}", "goal: {A: -2.8}"},
                                   {"  epsilon: 0.1\n", "  epsilon: 0.1\n  plot: [A, D]\n"}})
        text.replace(text.find(from), from.size(), to);
    const std::string problem = scratch("wrap.yaml"), out = scratch("wrap.json"), svg = scratch("wrap.svg");
    std::ofstream(problem) << text;
    const CliRun r = runCli("plan " + problem + " --out " + out + " --svg " + svg);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = readJson(out);
    EXPECT_LT(j["length"].get<double>(), 1.0);  // not the long way round (5.7 rad of the crank alone)
    int wraps = 0;
    for (std::size_t k = 1; k < j["states"].size(); ++k)
        wraps += std::abs(j["states"][k]["A"].get<double>() - j["states"][k - 1]["A"].get<double>()) > M_PI;
    EXPECT_EQ(wraps, 1);
    // One polyline per side of the wrap, with no step across the 700 px frame.
    const std::string picture = readText(svg);
    std::size_t polylines = 0;
    double longest = 0.0;
    for (std::size_t at = picture.find("<polyline"); at != std::string::npos; at = picture.find("<polyline", at + 1))
    {
        ++polylines;
        const std::size_t begin = picture.find("points=\"", at) + 8, end = picture.find('"', begin);
        std::istringstream points(picture.substr(begin, end - begin));
        double x, y, px = 0.0, py = 0.0;
        char comma;
        for (bool first = true; points >> x >> comma >> y; first = false, px = x, py = y)
            if (!first)
                longest = std::max(longest, std::hypot(x - px, y - py));
    }
    EXPECT_EQ(polylines, 2u);
    EXPECT_LT(longest, 100.0);
}

TEST(PlanCli, TinyChartsDoNotCloseTheAtlasOnTheirOwn)
{
    // With r = 1e-5 the cuts of a chart's polytope sit about r²/2 = 5e-11 from its centre, below
    // the absolute 1e-10 that their tolerance used to have: the atlas closed after 6 charts and
    // claimed no_path. Now it keeps growing until the time limit.
    const std::string file = sinusoidVariant("tiny-r", "  r: 0.25\n", "  r: 1.0e-5\n");
    const std::string out = scratch("tiny-r.json");
    const CliRun r = runCli("plan " + file + " --time-limit 0.5 --out " + out);
    EXPECT_EQ(r.status, 1) << r.err;
    const nlohmann::json j = readJson(out);
    EXPECT_EQ(j["status"], "timeout");
    EXPECT_GT(j["charts"].get<int>(), 1000);
}

TEST(PlanCli, ANoPathWhoseAtlasCouldNotExpandSaysSo)
{
    // epsilon = 1e-9 fails (5.10) at every step r/2^k: the two query charts close at once. The
    // closure is no proof that the goal is out of reach, and path.json and stderr say why.
    const std::string file = sinusoidVariant("tiny-epsilon", "  epsilon: 0.25\n", "  epsilon: 1.0e-9\n");
    const std::string out = scratch("tiny-epsilon.json");
    const CliRun r = runCli("plan " + file + " --out " + out);
    EXPECT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = readJson(out);
    EXPECT_EQ(j["status"], "no_path");
    EXPECT_GT(j["failed_expansions"].get<int>(), 0);
    EXPECT_NE(r.err.find("plan: note: the atlas closed with " + std::to_string(j["failed_expansions"].get<int>()) +
                         " vertices where no chart could be made"),
              std::string::npos)
        << r.err;

    // A closed atlas without them has no such note (Example 1 across the singularity locus); it
    // is told why instead: the start and goal have opposite signs of det L_y.
    const std::string closed = scratch("disconnected-note.json");
    const CliRun d = runCli("plan " + singularis::test::modelPath("three-rrr-disconnected") + " --out " + closed);
    EXPECT_EQ(readJson(closed)["status"], "no_path");
    EXPECT_EQ(readJson(closed)["failed_expansions"], 0);
    EXPECT_EQ(d.err.find("plan: note: the atlas closed"), std::string::npos) << d.err;
    EXPECT_NE(d.err.find("plan: note: the start and the goal have opposite signs of the watched determinant"),
              std::string::npos) << d.err;
    // A query within one component has neither.
    const CliRun same = runCli("plan " + singularis::test::modelPath("sinusoid-plan") + " --out " + closed);
    EXPECT_EQ(same.err.find("plan: note:"), std::string::npos) << same.err;
}

TEST(PlanCli, TheDefaultMemoryBoundFollowsTheProcesssAddressSpaceLimit)
{
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer needs an unlimited address space";
#endif
    // Under `ulimit -v` the INRIA hand's A* ran out of address space: std::bad_alloc, an internal
    // error (exit 1) and no path.json. Half of that limit is now max_memory's default.
    const std::string out = scratch("ulimit.json");
    const std::string command = "ulimit -v 400000 && " + std::string(SINGULARIS_CLI) + " plan " +
                                inriaWithSmallCharts("inria-ulimit.yaml") +
                                " --planner atlas_astar --time-limit 60 --out " + out + " 2>&1";
    const CliRun r = singularis::test::runShell(command);
    EXPECT_EQ(r.status, 1) << r.out;
    const nlohmann::json j = readJson(out);
    EXPECT_EQ(j["status"], "timeout");
    EXPECT_EQ(j["stopped_by"], "max_memory");
    EXPECT_GT(j["charts"].get<int>(), 10);
}

TEST(PlanCli, TimeLimitGivesTimeoutWithExitOne)
{
    const std::string out = scratch("timeout.json");
    const CliRun r = runCli("plan " + singularis::test::modelPath("three-rrr-mode-change") + " --time-limit 0.01 --out " + out);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(readJson(out)["status"], "timeout");
    EXPECT_EQ(readJson(out)["stopped_by"], "time_limit");
    EXPECT_TRUE(readJson(out)["failure"].is_null());
    EXPECT_NE(r.err.find("(stopped by time_limit)"), std::string::npos) << r.err;

    // The path refinement obeys the limit too: a tiny delta made it run on, past any limit.
    const std::string tiny = sinusoidVariant("tiny-delta", "  r: 0.25\n", "  r: 0.25\n  delta: 1.0e-9\n");
    const CliRun t = runCli("plan " + tiny + " --time-limit 0.5 --out " + out);
    EXPECT_EQ(t.status, 1) << t.err;
    EXPECT_EQ(readJson(out)["status"], "timeout");
}

TEST(PlanCli, TheAtlasLimitThatStoppedThePlannerIsNamed)
{
    const std::string out = scratch("limits.json");
    const CliRun solved = runCli("plan " + singularis::test::modelPath("sinusoid-plan") + " --out " + out);
    ASSERT_EQ(solved.status, 0) << solved.err;
    EXPECT_TRUE(readJson(out)["stopped_by"].is_null());

    const std::string charts = sinusoidVariant("max-charts", "  r: 0.25\n", "  r: 0.25\n  max_charts: 5\n");
    const CliRun c = runCli("plan " + charts + " --out " + out);
    EXPECT_EQ(c.status, 1) << c.err;
    EXPECT_EQ(readJson(out)["status"], "timeout");
    EXPECT_EQ(readJson(out)["stopped_by"], "max_charts");
    EXPECT_EQ(readJson(out)["charts"], 5);
    EXPECT_NE(c.err.find("(stopped by max_charts)"), std::string::npos) << c.err;

    // A few kilobytes hold a few charts of the 2-D atlas (the solved run needs hundreds).
    const std::string memory = sinusoidVariant("max-memory", "  r: 0.25\n", "  r: 0.25\n  parameters: {max_memory: 0.01}\n");
    const CliRun m = runCli("plan " + memory + " --out " + out);
    EXPECT_EQ(m.status, 1) << m.err;
    EXPECT_EQ(readJson(out)["stopped_by"], "max_memory");
    EXPECT_LT(readJson(out)["charts"].get<std::size_t>(), 20u);
    EXPECT_NE(m.err.find("(stopped by max_memory)"), std::string::npos) << m.err;

    // A hexapod's 6-D charts: 10 MB hold a few dozen of the INRIA hand's.
    const std::string hand = inriaWithSmallCharts("inria-max-memory.yaml", "  parameters: {max_memory: 10}\n");
    const CliRun h = runCli("plan " + hand + " --out " + out);
    EXPECT_EQ(h.status, 1) << h.err;
    const nlohmann::json j = readJson(out);
    EXPECT_EQ(j["status"], "timeout");
    EXPECT_EQ(j["stopped_by"], "max_memory");
    EXPECT_GT(j["charts"].get<std::size_t>(), 2u);
    EXPECT_LT(j["charts"].get<std::size_t>(), 100u);
}

TEST(PlanCli, AnInfiniteTimeLimitMeansNoLimitAndAGoalAtTheStartIsReachedAtOnce)
{
    // OMPL's timed condition overflows on +inf and stopped at once; and a goal equal to the start
    // made a detour through other charts.
    const std::string out = scratch("inf.json");
    CliRun r = runCli("plan " + singularis::test::modelPath("sinusoid-plan") + " --time-limit inf --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readJson(out)["status"], "solved");
    // The same in the file, as YAML's .inf.
    r = runCli("plan " + sinusoidVariant("inf-in-file", "  r: 0.25\n", "  r: 0.25\n  time_limit: .inf\n") + " --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readJson(out)["status"], "solved");

    const std::string same = sinusoidVariant("start-is-goal", "goal: {q2: 4.325", "goal: {q2: -4.325");
    r = runCli("plan " + same + " --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = readJson(out);
    EXPECT_EQ(j["status"], "solved");
    ASSERT_EQ(j["states"].size(), 2u);
    EXPECT_NEAR(j["length"].get<double>(), 0.0, 1e-9);
    EXPECT_NEAR(j["states"][1]["q2"].get<double>(), -4.325, 1e-9);
    EXPECT_EQ(j["charts"].get<int>(), 1);
}

TEST(PlanCli, BadInputIsReportedWithFileLineAndColumn)
{
    struct Case
    {
        std::string name, from, to, expected;
    };
    const std::vector<Case> cases = {
        {"unknown_key", "  r: 0.25\n", "  r: 0.25\n  radius: 1\n", ":22:3: unknown key 'radius' in 'planning'"},
        {"bad_avoid", "avoid: forward", "avoid: sideways", ":19:10: unknown value 'sideways' of 'avoid'"},
        {"small_b_max", "b_max: 12", "b_max: 5", ":17:10: the start configuration has |b| = 1/|det| = 10.58"},
        {"bad_number", "epsilon: 0.25", "epsilon: -1", ":22:12: expected 'epsilon' as a positive number"},
        {"unknown_coordinate", "goal: {q2: 4.325", "goal: {q9: 4.325", ":18:10: 'goal' names 'q9'"},
        {"unknown_parameter", "  plot:", "  parameters: {range: 2}\n  plot:", ":23:16: planner AtlasAStar has no parameter 'range'"},
        {"rejected_parameter", "  plot:", "  parameters: {alpha: 2}\n  plot:", ":23:23: planner AtlasAStar rejects '2' for 'alpha'"},
        {"bad_simplify", "  r: 0.25\n", "  r: 0.25\n  simplify_equations: maybe\n",
         ":22:23: expected 'simplify_equations' as true or false"},
        {"repeated_start", "start: {q2: -4.325, q3: -0.378}", "start: {q2: -4.325, q3: -0.378, q2: -4.3}",
         ":17:35: 'q2' is given twice in 'start'"},
        {"repeated_seed", "seed: {q1: -0.0001, q2: -4.325, q3: -0.378}", "seed: {q1: -0.0001, q2: -4.325, q3: -0.378, q3: 1}",
         ":15:45: 'q3' is given twice in 'seed'"},
        {"goal_out_of_range", "goal: {q2: 4.325", "goal: {q2: 5.5",
         ":18:9: the goal configuration has q2 = 5.5, outside its range [-5, 5]"},
        {"overdetermined_start", "start: {q2: -4.325, q3: -0.378}", "start: {q1: 0.1, q2: -4.325, q3: -0.378}",
         ":17:10: the start configuration could not be completed by Newton"},
        {"unknown_planner_in_file", "  r: 0.25\n", "  r: 0.25\n  planner: ompl:Foo\n", ":22:12: unknown planner 'ompl:Foo'"},
        {"plot_twice", "plot: [q2, q3]", "plot: [q2, q2]", ":23:14: 'plot' names 'q2' twice"},
        {"parameter_twice", "  r: 0.25\n", "  r: 0.25\n  parameters: {r: 0.3}\n",
         ":22:16: 'r' is given both in 'planning' and in 'parameters'"},
        {"second_document", "  plot: [q2, q3]\n", "  plot: [q2, q3]\n---\nname: other\n", ":25:1: a second YAML document"},
    };
    for (const Case &c : cases)
    {
        const std::string problem = sinusoidVariant(c.name, c.from, c.to);
        const CliRun r = runCli("plan " + problem + " --out " + scratch(c.name + ".json"));
        EXPECT_EQ(r.status, 2) << c.name << ": " << r.err;
        EXPECT_NE(r.err.find(problem + c.expected), std::string::npos) << c.name << ": " << r.err;
        EXPECT_FALSE(std::filesystem::exists(scratch(c.name + ".json"))) << c.name;
    }
    const std::string model = singularis::test::modelPath("sinusoid-plan");
    EXPECT_EQ(runCli("plan " + model + " --planner ompl:NoSuchPlanner --out " + scratch("x.json")).status, 2);
    {
        // An overconstrained linkage (a spherical four-bar in spatial joints, 29 equations of rank 26).
        const std::string file = scratch("spherical-four-bar.yaml");
        std::ofstream(file) << "name: spherical-four-bar\n"
                               "constants: {a0: \"pi/3\", a1: \"pi/9\", a2: \"11*pi/36\", a3: \"pi/4\"}\n"
                               "kind: spatial\n"
                               "links: [ground, crank, coupler, rocker]\n"
                               "joints:\n"
                               "  - {name: A, type: revolute, between: [ground, crank], at: {ground: [0, 0, 0], crank: [0, 0, 0]},\n"
                               "     axis: {ground: [0, 0, 1], crank: [0, 0, 1]}, actuated: true}\n"
                               "  - {name: B, type: revolute, between: [crank, coupler], at: {crank: [0, 0, 0], coupler: [0, 0, 0]},\n"
                               "     axis: {crank: [\"sin(a1)\", 0, \"cos(a1)\"], coupler: [0, 0, 1]}}\n"
                               "  - {name: C, type: revolute, between: [coupler, rocker], at: {coupler: [0, 0, 0], rocker: [0, 0, 0]},\n"
                               "     axis: {coupler: [\"sin(a2)\", 0, \"cos(a2)\"], rocker: [\"sin(a3)\", 0, \"cos(a3)\"]}}\n"
                               "  - {name: D, type: revolute, between: [ground, rocker], at: {ground: [0, 0, 0], rocker: [0, 0, 0]},\n"
                               "     axis: {ground: [\"sin(a0)\", 0, \"cos(a0)\"], rocker: [0, 0, 1]}}\n"
                               "seed: {A: 0.3, B: 0.63558, C: 0.92795, D: 1.50539}\n"
                               "planning:\n"
                               "  start: {A: 0.3}\n"
                               "  goal: {A: 2.5}\n"
                               "  avoid: forward\n"
                               "  b_max: 10\n";
        const CliRun r = runCli("plan " + file + " --out " + scratch("spherical.json"));
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find("equations have rank 26"), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(scratch("spherical.json")));
    }
    EXPECT_EQ(runCli("plan " + model).status, 2);  // --out is required
    {
        const CliRun r = runCli("plan --out " + scratch("nofile.json"));
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find("missing the file argument"), std::string::npos) << r.err;  // not "--file"
    }
    if (std::filesystem::is_character_file("/dev/full"))
    {
        // A device that cannot be written: the path file is not left behind either.
        const CliRun r = runCli("plan " + model + " --out " + scratch("full.json") + " --svg /dev/full");
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_FALSE(std::filesystem::exists(scratch("full.json")));
    }
    EXPECT_EQ(runCli("plan " + singularis::test::modelPath("sinusoid") + " --out " + scratch("y.json")).status, 2);
}

TEST(DemoCli, SinusoidSingularitiesAndAPathAroundThemInOnePicture)
{
    // The bundled demo: the forward singularities of the sinusoid of Sect. 5.4 (q3 = 0 and the
    // rings beta*(q2^2 + q3^2) = k*pi, on q1 = alpha*cos(beta*(q2^2 + q3^2))), and the A* path.
    const std::string dir = scratch("demo");
    const CliRun r = runCli("demo --out-dir " + dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json boxes = readJson(dir + "/singularities.json");
    EXPECT_EQ(boxes["set"], "forward");
    EXPECT_TRUE(boxes["stats"]["complete"].get<bool>());
    ASSERT_GT(boxes["boxes"].size(), 1000u);
    const double alpha = 0.5, beta = 0.25, sigma = 0.05;
    bool onLine = false, onRing = false;
    for (const auto &b : boxes["boxes"])
    {
        std::array<double, 3> c{};
        for (int i = 0; i < 3; ++i)
            c[i] = 0.5 * (b["lo"][i].get<double>() + b["hi"][i].get<double>());
        const double rho2 = c[1] * c[1] + c[2] * c[2];
        EXPECT_NEAR(c[0], alpha * std::cos(beta * rho2), sigma);
        // Distance to the nearest ring k*pi/beta = rho^2, or to the line q3 = 0.
        const double ring = std::abs(std::sqrt(rho2) - std::sqrt(std::round(beta * rho2 / M_PI) * M_PI / beta));
        EXPECT_LT(std::min(std::abs(c[2]), ring), sigma) << c[1] << ", " << c[2];
        onLine = onLine || std::abs(c[2]) < sigma;
        onRing = onRing || ring < sigma;
    }
    EXPECT_TRUE(onLine && onRing);

    const nlohmann::json path = readJson(dir + "/path.json");
    ASSERT_EQ(path["status"], "solved");
    EXPECT_LT(path["residual_max"].get<double>(), 1e-8);
    const double startDet = path["det_Ly"][0].get<double>();
    for (const auto &det : path["det_Ly"])  // the start's sign, |det| >= 1/b_max
    {
        EXPECT_GT(det.get<double>() * startDet, 0.0);
        EXPECT_GE(std::abs(det.get<double>()), 1.0 / 12.0 - 1e-9);
    }
    const std::string svg = readText(dir + "/demo.svg");
    EXPECT_NE(svg.find("<polyline"), std::string::npos);
    std::size_t rects = 0;
    for (auto at = svg.find("<rect x="); at != std::string::npos; at = svg.find("<rect x=", at + 1))
        ++rects;
    EXPECT_GT(rects, 1000u);

    EXPECT_EQ(runCli("demo --sigma 0 --out-dir " + dir + "/bad").status, 2);
    EXPECT_FALSE(std::filesystem::exists(dir + "/bad"));
    // A bad problem file leaves no output folder behind either.
    const std::string bad = sinusoidVariant("demo-bad", "epsilon: 0.25", "epsilon: -1");
    EXPECT_EQ(runCli("demo --problem " + bad + " --out-dir " + dir + "/bad-problem").status, 2);
    EXPECT_FALSE(std::filesystem::exists(dir + "/bad-problem"));
    // An output folder that cannot be made (below a file) is named in a usage error.
    std::ofstream(dir + "/a-file") << "x\n";
    const CliRun below = runCli("demo --out-dir " + dir + "/a-file/out");
    EXPECT_EQ(below.status, 2);
    EXPECT_NE(below.err.find("cannot create the folder '" + dir + "/a-file/out'"), std::string::npos) << below.err;
}

TEST(PlanCli, CtrlCStopsThePlannerAndStillWritesThePathFile)
{
    // Runs `plan MODEL --planner PLANNER` and sends Ctrl-C `wait` after planning has started (the
    // "time limit" line); returns path.json, the exit code checked.
    const auto interrupted = [](const std::string &model, const char *planner, std::chrono::milliseconds wait) {
        const std::string out = scratch("interrupted.json"), err = scratch("interrupted.err");
        std::filesystem::remove(err);
        const pid_t child = fork();
        EXPECT_GE(child, 0);
        if (child == 0)
        {
            if (!std::freopen(err.c_str(), "w", stderr))
                std::_Exit(126);
            execl(SINGULARIS_CLI, SINGULARIS_CLI, "plan", model.c_str(), "--planner", planner, "--time-limit", "120",
                  "--out", out.c_str(), static_cast<char *>(nullptr));
            std::_Exit(127);
        }
        const auto started = std::chrono::steady_clock::now();
        while (readText(err).find("time limit") == std::string::npos &&
               std::chrono::steady_clock::now() - started < std::chrono::seconds(60))
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        std::this_thread::sleep_for(wait);
        kill(child, SIGINT);
        int status = 0;
        EXPECT_EQ(waitpid(child, &status, 0), child);
        EXPECT_TRUE(WIFEXITED(status)) << readText(err);
        EXPECT_EQ(WEXITSTATUS(status), 130) << planner;
        return readJson(out);
    };
    // RRTConnect never connects the two singularity-free components of three-rrr-disconnected:
    // Ctrl-C ends it with status timeout.
    const nlohmann::json j =
        interrupted(singularis::test::modelPath("three-rrr-disconnected"), "ompl:RRTConnect", std::chrono::milliseconds(200));
    EXPECT_EQ(j["status"], "timeout");
    EXPECT_TRUE(j["interrupted"].get<bool>());
    EXPECT_EQ(j["stopped_by"], "interrupt");
    EXPECT_LT(j["time_s"].get<double>(), 60.0);
    // PRMstar optimises until stopped: Ctrl-C ends it with its path, solved, and interrupted all
    // the same (it said "interrupted": false, exit code 0).
    const nlohmann::json p = interrupted(singularis::test::modelPath("sinusoid-plan"), "ompl:PRMstar", std::chrono::milliseconds(1500));
    EXPECT_EQ(p["status"], "solved");
    EXPECT_FALSE(p["states"].empty());
    EXPECT_TRUE(p["interrupted"].get<bool>());
    EXPECT_EQ(p["stopped_by"], "interrupt");
}

TEST(PlanCli, HexacraneSphereTaskIsSolvedAndEveryStateVerified)  // Sect. 6.4.2
{
    const std::string out = scratch("hexacrane.json"), svg = scratch("hexacrane.svg");
    const CliRun r = runCli("plan " + singularis::test::modelPath("hexacrane-sphere") + " --out " + out + " --svg " + svg);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = readJson(out);
    // The SVG: the charts of the 2-D sphere task as polygons, the path as one polyline of as many
    // points as path.json has states, on (w1, w2) (the pose parameters) by default.
    const std::string picture = readText(svg);
    EXPECT_EQ(picture.rfind("<svg", 0), 0u);
    EXPECT_NE(picture.find("w1 ["), std::string::npos);
    EXPECT_NE(picture.find("w2 ["), std::string::npos);
    std::size_t polygons = 0;
    for (auto at = picture.find("<polygon "); at != std::string::npos; at = picture.find("<polygon ", at + 1))
        ++polygons;
    EXPECT_EQ(polygons, j["charts"].get<std::size_t>());
    const auto line = picture.find("<polyline");
    ASSERT_NE(line, std::string::npos);
    EXPECT_EQ(picture.find("<polyline", line + 1), std::string::npos);
    const auto from = picture.find("points=\"", line) + 8;
    std::istringstream points(picture.substr(from, picture.find('"', from) - from));
    std::size_t count = 0;
    for (std::string point; points >> point;)
        ++count;
    EXPECT_EQ(count, j["states"].size());
    EXPECT_EQ(j["status"], "solved");
    EXPECT_EQ(j["planner"], "atlas_gbf");
    ASSERT_GT(j["states"].size(), 10u);
    EXPECT_EQ(j["verification"]["feasible_states"].get<std::size_t>(), j["states"].size());
    EXPECT_EQ(j["det_J_sign_changes"], 0);
    EXPECT_LT(j["residual_max"].get<double>(), 1e-8);
    for (const char *name : {"x", "y", "z", "phi", "theta", "sigma", "w1", "w2"})
        EXPECT_TRUE(j["states"][0].contains(name)) << name;
    EXPECT_NEAR(j["states"][0]["w1"].get<double>(), 0.55, 1e-9);
    EXPECT_NEAR(j["states"].back()["w1"].get<double>(), 2.63, 1e-6);
    // The arc cost (6.20) of the path is at least the great circle from q2 to q3.
    const double c = std::sin(0.75) * std::sin(0.75) * std::cos(2.08) + std::cos(0.75) * std::cos(0.75);
    EXPECT_GT(j["cost"].get<double>(), 130 * std::acos(c));
}

TEST(PlanCli, AHexapodStartOrGoalOutsideTheDomainIsToldWhichCoordinate)
{
    const std::string model = readText(singularis::test::modelPath("inria-left-hand"));
    for (const auto &[from, to, expected] :
         {std::tuple<std::string, std::string, std::string>{"domain: {x: [-0.3, 0.3]", "domain: {x: [-0.3, 0.03]",
                                                            "the goal lies outside the domain: x = 0.05 outside its range [-0.3, 0.03]"},
          {"start: {x: 0, y: 0, z: 0.55, phi: 0.5", "start: {x: 0, y: 0, z: 0.55, phi: -0.5",
           "the start lies outside the domain: phi = -0.5 outside its range [0, 3.14159] (the azimuth lies in [0, pi]"}})
    {
        std::string text = model;
        ASSERT_NE(text.find(from), std::string::npos) << from;
        const std::string file = scratch("inria-outside.yaml");
        std::ofstream(file) << text.replace(text.find(from), from.size(), to);
        const CliRun r = runCli("check " + file);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    }
}

TEST(PlanCli, APlannerThatGivesUpFailsAndSaysWhyInsteadOfTimingOut)
{
    // The Hexacrane with its forces in micronewtons: the rows of F_x that hold the forces are 1e-6
    // of the others, its rank test fails at the start and the atlas planner returns INVALID_START
    // at once. That was reported as a timeout "stopped by time_limit".
    std::string text = readText(singularis::test::modelPath("hexacrane-sphere"));
    for (const auto &[from, to] : {std::pair<std::string, std::string>{"force_limits: [0.1, 6.58]",
                                                                       "force_limits: [0.1e-6, 6.58e-6]"},
                                   {"\"-0.6*9.81\", 0, 0, 0], shape: 1.0e4", "\"-0.6*9.81e-6\", 0, 0, 0], shape: 1.0e16"},
                                   {"force_margin: 0.05", "force_margin: 0.05e-6"}})
    {
        ASSERT_NE(text.find(from), std::string::npos) << from;
        text.replace(text.find(from), from.size(), to);
    }
    const std::string file = scratch("hexacrane-micronewtons.yaml"), out = scratch("micronewtons.json");
    std::ofstream(file) << text;
    const CliRun r = runCli("plan " + file + " --out " + out);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("no chart at the start"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("plan: failed (invalid_start)"), std::string::npos) << r.err;
    const nlohmann::json j = readJson(out);
    EXPECT_EQ(j["status"], "failed");
    EXPECT_EQ(j["failure"], "invalid_start");
    EXPECT_TRUE(j["stopped_by"].is_null());
    EXPECT_EQ(j["interrupted"], false);
    EXPECT_TRUE(j["states"].empty());
}

TEST(PlanCli, AMarginOrRangeThatOmplsSpaceCannotTakeIsToldAtItsKey)
{
    // The slacks of (6.10)-(6.12) range up to the inverse of the margins: with 1e-20 the ambient
    // extent was beyond what OMPL's delta can be a fraction of, and OMPL's exception, naming no
    // key, came out as an internal error with exit code 1.
    const std::string model = readText(singularis::test::modelPath("hexacrane-sphere"));
    for (const auto &[from, to, expected] :
         {std::tuple<std::string, std::string, std::string>{"length_margin: 5", "length_margin: 1e-20",
                                                            ":57:18: the slack g_i of (6.10), leg 1 ranges over"},
          {"force_margin: 0.05", "force_margin: 1e-50", ":58:17: the slack s_i of (6.11), leg 1 ranges over"}})
    {
        std::string text = model;
        ASSERT_NE(text.find(from), std::string::npos) << from;
        const std::string file = scratch("hexacrane-margin.yaml");
        std::ofstream(file) << text.replace(text.find(from), from.size(), to);
        for (const std::string &command : {"check " + file, "plan " + file + " --out " + scratch("margin.json")})
        {
            const CliRun r = runCli(command);
            EXPECT_EQ(r.status, 2) << r.err;
            EXPECT_NE(r.err.find(file + expected), std::string::npos) << r.err;
            EXPECT_NE(r.err.find("give a larger '" + to.substr(0, to.find(':')) + "'"), std::string::npos) << r.err;
        }
        EXPECT_FALSE(std::filesystem::exists(scratch("margin.json")));
    }
}

TEST(PlanCli, APoseEquationThatIsNotFiniteIsToldAtTheEquation)
{
    // x = 1/0 had Newton fail on the start and the message sent the user to the start's seed.
    std::string text = readText(singularis::test::modelPath("hexacrane-sphere"));
    const std::string from = "- x = rs*cos(w1)*sin(w2)";
    ASSERT_NE(text.find(from), std::string::npos);
    const std::size_t at = text.find(from);
    text.replace(at, from.size(), "- x = 1/(w1 - w1)");
    const std::string file = scratch("hexacrane-infinite.yaml");
    std::ofstream(file) << text;
    const CliRun r = runCli("check " + file);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(file + ":48:7: pose equation 1 is not finite at the start's seed"), std::string::npos) << r.err;
}

TEST(PlanCli, HexapodPlanningKeysAreValidated)
{
    const std::string bad = scratch("hexacrane-bad.yaml");
    std::string text = readText(singularis::test::modelPath("hexacrane-sphere"));
    const std::string from = "cost: {sphere_arc:", to = "cost: {sphere_ark:";
    text.replace(text.find(from), from.size(), to);
    std::ofstream(bad) << text;
    const CliRun r = runCli("plan " + bad + " --out " + scratch("unused.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(bad + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unknown key 'sphere_ark'"), std::string::npos) << r.err;

    // Pose equations that repeat 'fixed' or name no coordinate: the manifold would have the
    // wrong dimension (a 0-chart "timeout" had followed).
    for (const auto &[equation, expected] :
         {std::pair<std::string, std::string>{"2*z = 500", "are not independent: 5 equations of rank 4 at the start"},
          {"1 = 1", "pose equation 1 names no pose coordinate or pose parameter"},
          // As many equations as pose coordinates, one of them redundant: not "no motion".
          {"2*z = 500\", \"phi = theta", "are not independent: 6 equations of rank 5 at the centre of the domain"}})
    {
        std::string robot = readText(singularis::test::modelPath("robocrane-rotation"));
        const std::string at = "  start: {phi: 3.0";
        robot.replace(robot.find(at), at.size(), "  pose_equations: [\"" + equation + "\"]\n" + at);
        const std::string file = scratch("robocrane-redundant.yaml");
        std::ofstream(file) << robot;
        const CliRun redundant = runCli("plan " + file + " --out " + scratch("redundant.json"));
        EXPECT_EQ(redundant.status, 2) << redundant.err;
        EXPECT_NE(redundant.err.find(file + ":48:"), std::string::npos) << redundant.err;
        EXPECT_NE(redundant.err.find(expected), std::string::npos) << redundant.err;
        EXPECT_FALSE(std::filesystem::exists(scratch("redundant.json")));
    }
}

TEST(PlanCli, AnOmplPlannerOnAHexapodStopsAtItsTimeLimit)
{
    // OMPL's geodesic walk to a sampled state in the 90-D ambient space of the INRIA hand took
    // RRTConnect 34 s past a 2 s limit: the constraint's projections now stop with the limit.
    const std::string out = scratch("inria-rrtconnect.json");
    const auto began = std::chrono::steady_clock::now();
    const CliRun r = runCli("plan " + singularis::test::modelPath("inria-left-hand") +
                            " --planner ompl:RRTConnect --time-limit 2 --out " + out);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    EXPECT_EQ(r.status, 1) << r.err;
    const nlohmann::json j = readJson(out);
    EXPECT_EQ(j["status"], "timeout");
    EXPECT_LT(seconds, 12.0) << r.err;
    // Without states nothing was verified: the counts are null like the margins, not 0.
    EXPECT_TRUE(j["states"].empty());
    EXPECT_TRUE(j["det_J_sign_changes"].is_null());
    EXPECT_TRUE(j["verification"]["feasible_states"].is_null());
    EXPECT_TRUE(j["verification"]["min_force_margin"].is_null());
}

TEST(PlanCli, AnOmplPlannerOnTheAtlasSpaceOfAHexapodReportsItsCharts)
{
    // OMPL's AtlasStateSpace makes charts as RRTConnect extends; path.json counted only ours (0).
    std::string text = readText(singularis::test::modelPath("hexacrane-sphere"));
    const std::string from = "  time_limit: 30\n";
    ASSERT_NE(text.find(from), std::string::npos);
    const std::string file = scratch("hexacrane-atlas-space.yaml"), out = scratch("hexacrane-atlas-space.json");
    std::ofstream(file) << text.replace(text.find(from), from.size(), from + "  space: atlas\n");
    const CliRun r = runCli("plan " + file + " --planner ompl:RRTConnect --time-limit 1 --out " + out);
    EXPECT_TRUE(r.status == 0 || r.status == 1) << r.err;  // solved or timeout
    const nlohmann::json json = readJson(out);
    EXPECT_GT(json["charts"].get<std::size_t>(), 1u);
    EXPECT_NE(r.err.find(", " + std::to_string(json["charts"].get<std::size_t>()) + " charts"), std::string::npos) << r.err;
}

TEST(PlanCli, HexapodSvgPlotsTheChosenCoordinatesAndBadInputWritesNothing)
{
    std::string text = readText(singularis::test::modelPath("hexacrane-sphere"));
    const std::string from = "  time_limit: 30\n";
    ASSERT_NE(text.find(from), std::string::npos);
    const std::string good = scratch("hexacrane-plot.yaml"), bad = scratch("hexacrane-plot-bad.yaml");
    std::ofstream(good) << std::string(text).replace(text.find(from), from.size(), from + "  plot: [x, z]\n");
    std::ofstream(bad) << std::string(text).replace(text.find(from), from.size(), from + "  plot: [x, w3]\n");
    const std::string svg = scratch("hexacrane-plot.svg"), out = scratch("hexacrane-plot.json");
    const CliRun r = runCli("plan " + good + " --out " + out + " --svg " + svg);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string picture = readText(svg);
    // x = 130 cos(w1) sin(w2), z = 306 + 130 cos(w2): the axis ranges lie within the sphere's.
    EXPECT_NE(picture.find("<text x=\"410\" y=\"800\" text-anchor=\"middle\" font-family=\"sans-serif\" "
                           "font-size=\"16\">x ["), std::string::npos);
    EXPECT_NE(picture.find(">z ["), std::string::npos);
    EXPECT_NE(picture.find("<polyline"), std::string::npos);

    const std::string none = scratch("never.svg"), unused = scratch("never.json");
    const CliRun rejected = runCli("plan " + bad + " --out " + unused + " --svg " + none);
    EXPECT_EQ(rejected.status, 2);
    EXPECT_NE(rejected.err.find(bad + ":"), std::string::npos) << rejected.err;
    EXPECT_NE(rejected.err.find("'plot' names 'w3'"), std::string::npos) << rejected.err;
    EXPECT_FALSE(std::filesystem::exists(none));
    EXPECT_FALSE(std::filesystem::exists(unused));
    const CliRun malformed = runCli("plan " + std::string(SINGULARIS_TEST_DATA_DIR) + "/bad/hexapod-contact-frame.yaml --out " +
                                    unused + " --svg " + none);
    EXPECT_EQ(malformed.status, 2);
    EXPECT_FALSE(std::filesystem::exists(none));
}

TEST(PlanCli, HexapodAnglesAreReportedInMinusPiPi)
{
    const std::string out = scratch("torsion.json");
    const CliRun r = runCli("plan " + std::string(SINGULARIS_TEST_DATA_DIR) + "/hexacrane-torsion.yaml --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = readJson(out);
    ASSERT_EQ(j["status"], "solved");
    EXPECT_EQ(j["verification"]["feasible_states"].get<std::size_t>(), j["states"].size());
    bool wrapped = false;
    for (const auto &state : j["states"])
    {
        const double sigma = state["sigma"].get<double>();
        EXPECT_GT(sigma, -M_PI);
        EXPECT_LE(sigma, M_PI);
        wrapped = wrapped || sigma < 0.0;
    }
    EXPECT_TRUE(wrapped);  // past σ = π the planner's 3.2 is reported as −3.1
    EXPECT_NEAR(j["states"][0]["sigma"].get<double>(), 3.0, 1e-9);
    EXPECT_NEAR(j["states"].back()["sigma"].get<double>(), -3.0, 1e-6);
}

TEST(PlanCli, KeysThePlannerDoesNotUseAreToldNotIgnoredSilently)
{
    const std::string out = scratch("ignored.json");
    const std::string penalty = modelVariant(singularis::test::modelPath("three-rrr-obstacle"), "penalty.yaml",
                                             {{"  plot:", "  collision_penalty: {weight: 20, clearance: 0.2}\n  plot:"}});
    const CliRun r = runCli("plan " + penalty + " --planner ompl:RRTConnect --time-limit 1 --out " + out);
    EXPECT_NE(r.err.find("plan: note: 'collision_penalty' weights the costs of the atlas planners only; ompl:RRTConnect "
                         "plans without it"),
              std::string::npos) << r.err;
    const std::string file = sinusoidVariant("space-atlas", "  r: 0.25\n", "  r: 0.25\n  space: atlas\n");
    const CliRun a = runCli("plan " + file + " --planner atlas_gbf --out " + out);
    EXPECT_EQ(a.status, 0) << a.err;
    EXPECT_NE(a.err.find("plan: note: 'space' is for OMPL's planners; atlas_gbf plans on its own atlas"), std::string::npos)
        << a.err;
}

TEST(PlanCli, AStartOrGoalInCollisionFailsAtOnceWithEveryPlanner)
{
    // The ball moved onto the goal's links (or the start's): the atlas planner reported no_path
    // after 158 charts, RRTConnect ran to its time limit.
    for (const auto &[to, failure] : {std::pair<std::string, std::string>{"pose: {xyz: [0.6, 1.2, 0.1]}", "invalid_goal"},
                                      {"pose: {xyz: [-0.3, 1.3, 0.1]}", "invalid_start"}})
    {
        const std::string file = modelVariant(std::string(SINGULARIS_TEST_DATA_DIR) + "/five-bar-obstacle.yaml",
                                              "ball-" + failure + ".yaml", {{"pose: {xyz: [0.9, 0.5, 0.1]}", to}});
        const std::string out = scratch("ball.json");
        for (const std::string planner : {"atlas_astar", "ompl:RRTConnect"})
        {
            const CliRun r = runCli("plan " + file + " --planner " + planner + " --time-limit 5 --out " + out);
            EXPECT_EQ(r.status, 1) << planner << "\n" << r.err;
            EXPECT_EQ(readJson(out)["status"], "failed") << planner;
            EXPECT_EQ(readJson(out)["failure"], failure) << planner;
            EXPECT_EQ(readJson(out)["charts"], 0) << planner;
        }
    }
}

TEST(PlanCli, AStartMayRepeatAFixedCoordinateWithTheSameValue)
{
    // As documented (a hexapod's may not): out.theta = 0 in the start and in 'fixed' of the 3-RRR.
    const std::string model = singularis::test::modelPath("three-rrr-plan"), from = "start: {out.x: 0.4, out.y: 0.6}";
    const std::string same = modelVariant(model, "fixed-same.yaml", {{from, "start: {out.x: 0.4, out.y: 0.6, out.theta: 0}"}});
    const std::string other = modelVariant(model, "fixed-other.yaml", {{from, "start: {out.x: 0.4, out.y: 0.6, out.theta: 0.1}"}});
    const CliRun r = runCli("check " + same);
    EXPECT_EQ(r.status, 0) << r.err;
    const CliRun bad = runCli("check " + other);
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("'out.theta' is 0.1 in 'start' but 0 in 'fixed'"), std::string::npos) << bad.err;
}

TEST(PlanCli, AnOmplPathThroughAnObstacleIsNotReportedAsSolved)
{
    // KPIECE1 on the projected space checks its motions, but the dense geodesic of its path cut
    // the box blockA (clearance -0.125), and path.json said "solved". Now every state of the path
    // is checked: a path kept as solved clears the box, analytically.
    const std::string file = std::string(SINGULARIS_TEST_DATA_DIR) + "/five-bar-obstacle.yaml", out = scratch("kpiece.json");
    const CliRun r = runCli("plan " + file + " --planner ompl:KPIECE1 --seed 1 --out " + out);
    const nlohmann::json j = readJson(out);
    if (j["status"] == "failed")
    {
        EXPECT_EQ(r.status, 1);
        EXPECT_EQ(j["failure"], "invalid_path");
        EXPECT_TRUE(j["states"].empty());
        EXPECT_NE(r.err.find("returned a path with"), std::string::npos) << r.err;
        return;
    }
    ASSERT_EQ(j["status"], "solved") << r.err;
    const auto boxClearance = [](double x0, double y0, double x1, double y1) {  // of the segment, to blockA
        double best = 1e9;
        for (int i = 0; i <= 400; ++i)
        {
            const double x = x0 + (x1 - x0) * i / 400.0, y = y0 + (y1 - y0) * i / 400.0;
            const double dx = std::abs(x - 1.0) - 0.1, dy = std::abs(y - 2.25) - 0.1;
            best = std::min(best, dx < 0 && dy < 0 ? std::max(dx, dy) : std::hypot(std::max(dx, 0.0), std::max(dy, 0.0)));
        }
        return best - 0.03;  // the capsules' radius
    };
    for (const auto &st : j["states"])
    {
        const double a1 = st["A1"].get<double>(), a2 = st["A2"].get<double>();
        const double px = st["out.x"].get<double>(), py = st["out.y"].get<double>();
        const double b1x = 1.2 * std::cos(a1), b1y = 1.2 * std::sin(a1), b2x = 2.0 + std::cos(a2), b2y = std::sin(a2);
        EXPECT_GT(std::min({boxClearance(0, 0, b1x, b1y), boxClearance(b1x, b1y, px, py), boxClearance(2.0, 0, b2x, b2y),
                            boxClearance(b2x, b2y, px, py)}),
                  0.0) << st;
    }
}

TEST(PlanCli, PlannerNamesAreMatchedInAnyLetterCaseAsInBenchmarkConfigs)
{
    const std::string out = scratch("case.json");
    for (const std::string planner : {"ompl:rrtconnect", "RRTCONNECT", "Atlas_GBF"})
    {
        const CliRun r = runCli("plan " + singularis::test::modelPath("sinusoid-plan") + " --planner " + planner + " --out " + out);
        EXPECT_EQ(r.status, 0) << planner << "\n" << r.err;
        EXPECT_EQ(readJson(out)["status"], "solved") << planner;
    }
    const CliRun unknown = runCli("plan " + singularis::test::modelPath("sinusoid-plan") + " --planner rrtconect --out " + out);
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.err.find("unknown planner 'rrtconect'"), std::string::npos) << unknown.err;
}

TEST(PlanCli, AnOutputThatIsTheInputFileIsRefusedAndTheFileKept)
{
    // `--out model.yaml` overwrote the model with the results.
    const std::string slider = scratch("slider-copy.yaml"), problem = scratch("sinusoid-copy.yaml"),
                      hexapod = scratch("hexacrane-copy.yaml");
    const std::string sliderText = readText(singularis::test::modelPath("three-slider")),
                      problemText = readText(singularis::test::modelPath("sinusoid-plan")),
                      hexapodText = readText(singularis::test::modelPath("hexacrane-sphere"));
    std::ofstream(slider) << sliderText;
    std::ofstream(problem) << problemText;
    std::ofstream(hexapod) << hexapodText;
    const std::string link = scratch("slider-link.json");
    std::filesystem::remove(link);
    std::filesystem::create_symlink(slider, link);
    for (const auto &[command, input] :
         {std::pair<std::string, std::string>{"singularities " + slider + " --set forward --sigma 0.1 --out " + slider, slider},
          {"singularities " + slider + " --set forward --sigma 0.1 --out " + scratch("b.json") + " --points " + link, link},
          {"plan " + problem + " --out " + problem, problem},
          {"plan " + problem + " --out " + scratch("p.json") + " --svg " + problem, problem},
          {"wrench-slice " + hexapod + " --axes x,z --range -300:300,150:550 --fix y=0,phi=0,theta=0.35,sigma=0 --svg " + hexapod,
           hexapod}})
    {
        const CliRun r = runCli(command);
        EXPECT_EQ(r.status, 2) << command << "\n" << r.err;
        EXPECT_NE(r.err.find("the output '" + input + "' is the input file"), std::string::npos) << r.err;
    }
    EXPECT_EQ(readText(slider), sliderText);
    EXPECT_EQ(readText(problem), problemText);
    EXPECT_EQ(readText(hexapod), hexapodText);
}

TEST(PlanCli, WrenchSliceMapsTheThreeRegions)  // Fig. 6.7
{
    const std::string svg = scratch("slice.svg");
    const CliRun r = runCli("wrench-slice " + singularis::test::modelPath("hexacrane-sphere") +
                            " --axes x,z --range -300:300,150:550 --fix y=0,phi=0,theta=0.35,sigma=0 --resolution 60 --svg " + svg);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["cells"], 3600);
    EXPECT_EQ(j["feasible"].get<int>() + j["length_violated"].get<int>() + j["force_violated"].get<int>(), 3600);
    EXPECT_GT(j["feasible"].get<int>(), 0);
    EXPECT_GT(j["length_violated"].get<int>(), 0);
    EXPECT_GT(j["force_violated"].get<int>(), 0);
    EXPECT_NE(readText(svg).find("#41ab5d"), std::string::npos);
    const CliRun bad = runCli("wrench-slice " + singularis::test::modelPath("hexacrane-sphere") +
                              " --axes x,z --range -300:300,150:550 --fix y=0 --svg " + svg);
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("--fix must give the four pose coordinates that are not --axes (missing: phi, theta, sigma)"),
              std::string::npos) << bad.err;
    // The values may use the file's constants (zc = 306, rs = 130): the same slice, cell by cell.
    const CliRun named = runCli("wrench-slice " + singularis::test::modelPath("hexacrane-sphere") +
                                " --axes x,z --range -300:300,150:zc+2*rs-16 --fix y=0*rs,phi=0,theta=0.35,sigma=0 "
                                "--resolution 60 --svg " + svg);
    ASSERT_EQ(named.status, 0) << named.err;
    EXPECT_EQ(nlohmann::json::parse(named.out), j);
    const CliRun unknown = runCli("wrench-slice " + singularis::test::modelPath("hexacrane-sphere") +
                                  " --axes x,z --range -300:300,150:550 --fix y=0,phi=0,theta=tilt,sigma=0 --svg " + svg);
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.err.find("expected a finite number for 'theta', got 'tilt'"), std::string::npos) << unknown.err;
    // Anchors of size 1e155 are spread out like the file's: not taken for one point (the squares
    // of their coordinates overflow).
    std::string huge = readText(singularis::test::modelPath("hexacrane-sphere"));
    huge.replace(huge.find("rb: 90 "), 7, "rb: 9e154 ");
    huge.replace(huge.find("zb: -75 "), 8, "zb: -7.5e154 ");
    const std::string hugeFile = scratch("huge-anchors.yaml");
    std::ofstream(hugeFile) << huge;
    const CliRun hugeRun = runCli("check " + hugeFile);
    EXPECT_EQ(hugeRun.err.find("anchors of"), std::string::npos) << hugeRun.err;
    EXPECT_NE(hugeRun.err.find("huge-anchors.yaml:"), std::string::npos) << hugeRun.err;
    // A mechanism file is not a hexapod file: said so, not "unknown key 'kind'".
    const CliRun mechanism = runCli("wrench-slice " + singularis::test::modelPath("three-rrr") +
                                    " --axes x,y --range 0:1,0:1 --fix z=0,phi=0,theta=0,sigma=0 --svg " + svg);
    EXPECT_EQ(mechanism.status, 2);
    EXPECT_NE(mechanism.err.find("expected a hexapod file, with a 'hexapod:' section"), std::string::npos) << mechanism.err;
}
