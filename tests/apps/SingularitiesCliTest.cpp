// End-to-end tests of `singularis singularities`: the JSON files, the portraits, bad flags,
// limits and Ctrl-C.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../mechanisms/TestModels.h"
#include "CliRunner.h"

namespace fs = std::filesystem;
using singularis::test::CliRun;
using singularis::test::runCli;
using singularis::test::readText;

namespace
{
    /** A fresh directory per test (tests of this file run in parallel processes). */
    std::string scratch()
    {
        const auto *info = testing::UnitTest::GetInstance()->current_test_info();
        const fs::path dir = fs::path(testing::TempDir()) / ("singularities_" + std::string(info->name()) + "_" +
                                                             std::to_string(getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir.string();
    }

    /** Minimal XML well-formedness: balanced, properly nested elements with quoted attributes;
        returns the root element's name, or "" when malformed. */
    std::string xmlRoot(const std::string &text, int &elements)
    {
        std::vector<std::string> stack;
        std::string root;
        elements = 0;
        for (std::size_t i = text.find('<'); i != std::string::npos; i = text.find('<', i + 1))
        {
            if (text.compare(i, 2, "<?") == 0 || text.compare(i, 2, "<!") == 0)
                continue;
            const std::size_t end = text.find('>', i);
            if (end == std::string::npos)
                return "";
            std::string tag = text.substr(i + 1, end - i - 1);
            if (std::count(tag.begin(), tag.end(), '"') % 2 != 0)
                return "";
            if (tag[0] == '/')
            {
                if (stack.empty() || stack.back() != tag.substr(1))
                    return "";
                stack.pop_back();
                continue;
            }
            const bool selfClosing = tag.back() == '/';
            const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
            ++elements;
            if (root.empty())
                root = name;
            else if (stack.empty())
                return "";  // a second root
            if (!selfClosing)
                stack.push_back(name);
        }
        return stack.empty() ? root : "";
    }

    std::size_t count(const std::string &text, const std::string &what)
    {
        std::size_t n = 0;
        for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1))
            ++n;
        return n;
    }

    const std::string kSlider = singularis::test::modelPath("three-slider");
}

TEST(SingularitiesCli, ForwardSetOfTheThreeSliderWritesBoxesAndPoints)
{
    const std::string dir = scratch();
    const CliRun r = runCli("singularities " + kSlider + " --set forward --sigma 0.01 --out " + dir +
                            "/boxes.json --points " + dir + "/points.json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("solution boxes in"), std::string::npos) << r.err;
    const auto boxes = nlohmann::json::parse(readText(dir + "/boxes.json"));
    EXPECT_EQ(boxes["set"], "forward");
    EXPECT_EQ(boxes["variables"], (std::vector<std::string>{"yA", "yB", "xC", "lambda1", "lambda2"}));
    ASSERT_FALSE(boxes["boxes"].empty());
    for (const auto &b : boxes["boxes"])
    {
        ASSERT_EQ(b["lo"].size(), 5u);
        ASSERT_EQ(b["hi"].size(), 5u);
        for (int i = 0; i < 5; ++i)
        {
            EXPECT_LE(b["lo"][i].get<double>(), b["hi"][i].get<double>());
            EXPECT_LE(b["hi"][i].get<double>() - b["lo"][i].get<double>(), 0.01 + 1e-12);
        }
        EXPECT_TRUE(b["certified"].is_boolean());
    }
    const auto &stats = boxes["stats"];
    for (const char *key : {"time_s", "boxes_processed", "lps_solved", "solution_boxes", "empty_boxes"})
        EXPECT_TRUE(stats[key].is_number()) << key;
    EXPECT_EQ(stats["complete"], true);
    EXPECT_EQ(stats["solution_boxes"].get<std::size_t>(), boxes["boxes"].size());
    EXPECT_TRUE(boxes["pending"].is_array() && boxes["pending"].empty());

    const auto points = nlohmann::json::parse(readText(dir + "/points.json"));
    EXPECT_EQ(points["complete"], true);
    int representatives = 0, rpm = 0, iim = 0;
    for (const auto &p : points["points"])
    {
        EXPECT_TRUE(p["coordinates"].contains("yA") && p["coordinates"].contains("xC")) << p;
        EXPECT_TRUE(p["output"].contains("yB")) << p;
        EXPECT_LT(p["residual"].get<double>(), 1e-9);
        EXPECT_LT(p["sigma_min_Ly"].get<double>(), 1e-6);
        EXPECT_TRUE(p["sigma_min_Lz"].is_number());
        const auto types = p["types"].get<std::vector<std::string>>();
        ASSERT_FALSE(types.empty());
        EXPECT_EQ(types[0], "forward");
        representatives += p["representative"].get<bool>() ? 1 : 0;
        rpm += std::count(types.begin(), types.end(), "RPM");
        iim += std::count(types.begin(), types.end(), "IIM");
    }
    EXPECT_EQ(representatives, 6);
    EXPECT_EQ(points["clusters"], 6);
    EXPECT_EQ(rpm, 4);
    EXPECT_EQ(iim, 2);
    EXPECT_FALSE(fs::exists(dir + "/boxes.json.tmp"));
}

TEST(SingularitiesCli, PointsWithoutOutputsHaveNullSigmaMinLz)
{
    const std::string dir = scratch();
    // The sinusoid has inputs only; its forward set is a curve: limit the run.
    const CliRun r = runCli("singularities " + singularis::test::modelPath("sinusoid") +
                            " --set forward --sigma 0.5 --max-boxes 300 --quiet --out " + dir + "/b.json --points " + dir +
                            "/p.json --max-points 5");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto points = nlohmann::json::parse(readText(dir + "/p.json"));
    ASSERT_FALSE(points["points"].empty());
    EXPECT_LE(points["points"].size(), 5u);
    for (const auto &p : points["points"])
    {
        EXPECT_TRUE(p["sigma_min_Lz"].is_null());
        EXPECT_TRUE(p["sigma_min_Ly"].is_number());
        EXPECT_TRUE(p["output"].empty());
    }
}

TEST(SingularitiesCli, TwoNamePortraitIsAWellFormedSvg)
{
    const std::string dir = scratch();
    const CliRun r = runCli("singularities " + kSlider + " --set inverse --sigma 0.01 --quiet --out " + dir +
                            "/b.json --plot yA,xC --svg " + dir + "/p.svg");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string svg = readText(dir + "/p.svg");
    int elements = 0;
    EXPECT_EQ(xmlRoot(svg, elements), "svg");
    const auto boxes = nlohmann::json::parse(readText(dir + "/b.json"));
    EXPECT_EQ(count(svg, "class=\"panel\""), 1u);
    EXPECT_GE(count(svg, "<rect "), boxes["boxes"].size() + 1);  // boxes, frame
    EXPECT_NE(svg.find(">yA</text>"), std::string::npos);
    EXPECT_NE(svg.find(">xC</text>"), std::string::npos);
    EXPECT_NE(svg.find("#1f77b4"), std::string::npos);  // inverse: blue (Sect. 3.4)
    EXPECT_FALSE(fs::exists(dir + "/p.html"));
}

TEST(SingularitiesCli, ThreeNamePortraitHasThreeViewsAndASelfContainedViewer)
{
    const std::string dir = scratch();
    const CliRun r = runCli("singularities " + kSlider + " --set cspace --sigma 0.1 --quiet --out " + dir +
                            "/b.json --plot yA,yB,xC --svg " + dir + "/p.svg");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string svg = readText(dir + "/p.svg");
    int elements = 0;
    EXPECT_EQ(xmlRoot(svg, elements), "svg");
    EXPECT_EQ(count(svg, "class=\"panel\""), 3u);
    const std::string html = readText(dir + "/p.html");
    ASSERT_FALSE(html.empty());
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_NE(html.find("<canvas"), std::string::npos);
    EXPECT_NE(html.find("<script>"), std::string::npos);
    EXPECT_NE(html.find("\"axes\""), std::string::npos);
    EXPECT_EQ(html.find("http"), std::string::npos);  // no external resources
    EXPECT_EQ(html.find("src="), std::string::npos);
    EXPECT_NE(html.find("</html>"), std::string::npos);
}

TEST(SingularitiesCli, BadFlagsExitWithCode2AndWriteNothing)
{
    const std::string dir = scratch();
    const std::string out = " --out " + dir + "/b.json";
    struct Case
    {
        std::string arguments;
        std::string message;
    };
    const Case cases[] = {
        {kSlider + " --set sideways --sigma 0.1" + out, "unknown singularity set 'sideways'"},
        {kSlider + " --set forward --sigma 0" + out, "--sigma must be a positive number"},
        {kSlider + " --set forward --sigma -1" + out, "--sigma must be a positive number"},
        {kSlider + " --set forward --sigma 0.1 --epsilon 0" + out, "--epsilon must be a positive number"},
        {kSlider + " --set RI --sigma 0.1 --epsilon 2" + out, "--epsilon must be below 1"},
        {kSlider + " --set forward --sigma 0.1 --max-points 3" + out, "--max-points needs --points FILE"},
        {kSlider + " --set forward --sigma 0.1 --threads -1" + out, "--threads must be at least 1"},
        {kSlider + " --set forward --sigma abc" + out, "sigma"},
        {kSlider + " --set forward --sigma 0.1 --plot yA --svg " + dir + "/p.svg" + out, "2 or 3 comma-separated names"},
        {kSlider + " --set forward --sigma 0.1 --plot yA,yB,xC,yA --svg " + dir + "/p.svg" + out, "2 or 3"},
        {kSlider + " --set forward --sigma 0.1 --plot yA,nope --svg " + dir + "/p.svg" + out, "'nope' is neither a named coordinate nor a variable; valid names: the named coordinates yA, yB, xC, "
         "or the variables yA, yB, xC, lambda1, lambda2"},
        {kSlider + " --set forward --sigma 0.1 --plot yA,yA --svg " + dir + "/p.svg" + out, "--plot names 'yA' twice"},
        {kSlider + " --set forward --sigma 0.1 --plot yA,xC" + out, "--plot needs --svg"},
        {kSlider + " --set forward --sigma 0.1 --svg " + dir + "/p.svg" + out, "--svg needs --plot"},
        {kSlider + " --set forward --sigma 0.1 --fix qq=1" + out, "unknown coordinate 'qq'"},
        {kSlider + " --set forward" + out, "sigma"},
        {kSlider + " --set forward --sigma 0.1", "out"},
        {singularis::test::modelPath("sinusoid") + " --set inverse --sigma 0.1" + out,
         "inverse singularities need outputs: the file has none"},
        {dir + "/missing.yaml --set forward --sigma 0.1" + out, "missing.yaml"},
        // Outputs are checked before the computation, and all are written or none.
        {kSlider + " --set forward --sigma 0.1" + out + " --points /nonexistent/p.json", "cannot write '/nonexistent/p.json'"},
        {kSlider + " --set forward --sigma 0.1" + out + " --points " + dir + "/b.json", "the output files must differ"},
        {kSlider + " --set forward --sigma 0.1 --fix yA=1,yA=2" + out, "'yA' is given twice"},
        {dir + " --set forward --sigma 0.1" + out, "is a directory"},
    };
    for (const Case &c : cases)
    {
        const CliRun r = runCli("singularities " + c.arguments);
        EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.arguments << "\n" << r.err;
    }
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(SingularitiesCli, ALimitStopsTheRunAndStillWritesTheBoxes)
{
    const std::string dir = scratch();
    const CliRun r = runCli("singularities " + kSlider + " --set cspace --sigma 0.001 --max-boxes 5 --quiet --out " + dir +
                            "/b.json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto boxes = nlohmann::json::parse(readText(dir + "/b.json"));
    EXPECT_EQ(boxes["stats"]["complete"], false);
    EXPECT_EQ(boxes["stats"]["interrupted"], false);
    EXPECT_LE(boxes["stats"]["boxes_processed"].get<long>(), 5 + 2);
    // The boxes left unexplored are written too: with the solution boxes they enclose the whole
    // C-space, the ellipses yB = +-yA, yA^2 + xC^2 = 1.
    const auto &pending = boxes["pending"];
    ASSERT_EQ(static_cast<long>(pending.size()), boxes["stats"]["pending_boxes"].get<long>());
    ASSERT_GT(pending.size(), 0u);
    const auto inside = [](const nlohmann::json &box, const std::array<double, 3> &q) {
        for (std::size_t i = 0; i < 3; ++i)
            if (q[i] < box["lo"][i].get<double>() - 1e-12 || q[i] > box["hi"][i].get<double>() + 1e-12)
                return false;
        return true;
    };
    for (int k = 0; k < 720; ++k)
    {
        const double t = 2.0 * M_PI * k / 720.0;
        for (const double sign : {1.0, -1.0})
        {
            const std::array<double, 3> q{std::sin(t), sign * std::sin(t), std::cos(t)};  // yA, yB, xC
            bool found = false;
            for (const auto &b : boxes["boxes"])
                found = found || inside(b, q);
            for (const auto &b : pending)
                found = found || inside(b, q);
            EXPECT_TRUE(found) << "t = " << t << ", sign " << sign;
        }
    }
    // The points say so as well.
    const CliRun p = runCli("singularities " + kSlider + " --set forward --sigma 0.001 --max-boxes 5 --quiet --out " + dir +
                            "/f.json --points " + dir + "/p.json");
    ASSERT_EQ(p.status, 0) << p.err;
    const auto points = nlohmann::json::parse(readText(dir + "/p.json"));
    EXPECT_EQ(points["complete"], false);
    EXPECT_EQ(points["interrupted"], false);
}

TEST(SingularitiesCli, CtrlCStopsTheRunAndStillWritesWhatWasFound)
{
    const std::string dir = scratch();
    const std::string out = dir + "/b.json";
    const std::string model = singularis::test::modelPath("three-rrr");
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
        std::freopen("/dev/null", "w", stderr);
        execl(SINGULARIS_CLI, SINGULARIS_CLI, "singularities", model.c_str(), "--set", "forward", "--sigma", "0.005",
              "--out", out.c_str(), static_cast<char *>(nullptr));
        std::_Exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    kill(child, SIGINT);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    const auto boxes = nlohmann::json::parse(readText(out));
    EXPECT_EQ(boxes["stats"]["complete"], false);
    EXPECT_EQ(boxes["stats"]["interrupted"], true);
    EXPECT_FALSE(fs::exists(out + ".tmp"));
}

TEST(SingularitiesCli, AFixedAngleSliceHoldsThatAngleOnly)
{
    // --fix A=0.7 adds sin(A − 0.7) = 0, which A = 0.7 − π also solves: the slice keeps
    // cos(A − 0.7) ≥ 0. An offset slider-crank (crank 1, rod 2.5, offset 0.5) at A = 0.7 has two
    // assemblies, P = cos 0.7 ± sqrt(2.5² − (0.5 − sin 0.7)²).
    const std::string dir = scratch();
    const std::string file = dir + "/slider-crank.yaml";
    std::ofstream(file) << "name: slider_crank\n"
                           "constants: {r: 1.0, l: 2.5, e: 0.5}\n"
                           "kind: planar\n"
                           "links: [ground, crank, rod, slider]\n"
                           "joints:\n"
                           "  - {name: A, type: revolute, between: [ground, crank], at: {ground: [0, 0], crank: [0, 0]}}\n"
                           "  - {name: B, type: revolute, between: [crank, rod], at: {crank: [r, 0], rod: [0, 0]}}\n"
                           "  - {name: C, type: revolute, between: [rod, slider], at: {rod: [l, 0], slider: [0, 0]}}\n"
                           "  - {name: P, type: prismatic, between: [ground, slider], at: {ground: [0, e], slider: [0, 0]},\n"
                           "     axis: {ground: [1, 0]}, actuated: true}\n"
                           "seed: {A: 0.7, B: -0.7577, C: 0.0577, P: 3.2607}\n";
    const CliRun r = runCli("singularities " + file + " --set cspace --fix A=0.7 --sigma 0.01 --quiet --out " + dir +
                            "/boxes.json --points " + dir + "/points.json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto points = nlohmann::json::parse(readText(dir + "/points.json"))["points"];
    ASSERT_EQ(points.size(), 2u);
    const double root = std::sqrt(2.5 * 2.5 - std::pow(0.5 - std::sin(0.7), 2));
    std::vector<double> p;
    for (const auto &point : points)
    {
        EXPECT_NEAR(point["coordinates"]["A"].get<double>(), 0.7, 1e-9);
        p.push_back(point["coordinates"]["P"].get<double>());
    }
    std::sort(p.begin(), p.end());
    EXPECT_NEAR(p[0], std::cos(0.7) - root, 1e-9);
    EXPECT_NEAR(p[1], std::cos(0.7) + root, 1e-9);
}

TEST(SingularitiesCli, TheRpmSetOfAnAsymmetricFiveBarIsComputedWithoutACrash)
{
    // Its LPs held elements below the zero tolerance of CLP's factorization, which returned NaNs
    // until CLP's own assertion ended the process (exit 134). A generic five-bar has no RPM
    // singularity: the search completes with no box.
    const std::string dir = scratch();
    const CliRun r = runCli("singularities " + std::string(SINGULARIS_TEST_DATA_DIR) +
                            "/five-bar-asymmetric.yaml --set RPM --sigma 0.3 --quiet --out " + dir + "/b.json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto boxes = nlohmann::json::parse(readText(dir + "/b.json"));
    EXPECT_EQ(boxes["stats"]["complete"], true);
    EXPECT_EQ(boxes["boxes"].size(), 0u);
}

TEST(SingularitiesCli, AnOverconstrainedLinkageIsAnInputErrorNotACrash)
{
    // A planar four-bar written with spatial revolute joints: 29 equations of rank 26. Its LP
    // relaxations made CLP abort on an assertion; the command now refuses the file.
    const std::string dir = scratch();
    const std::string file = dir + "/four-bar-spatial.yaml";
    std::ofstream(file) << "name: four_bar_spatial\n"
                           "constants: {lAD: 2.0, lAB: 1.2, lBC: 1.0, lDC: 1.5}\n"
                           "kind: spatial\n"
                           "links: [ground, crank, coupler, rocker]\n"
                           "joints:\n"
                           "  - {name: A, type: revolute, between: [ground, crank], at: {ground: [0, 0, 0], crank: [0, 0, 0]},\n"
                           "     axis: {ground: [0, 0, 1], crank: [0, 0, 1]}, actuated: true}\n"
                           "  - {name: B, type: revolute, between: [crank, coupler], at: {crank: [lAB, 0, 0], coupler: [0, 0, 0]},\n"
                           "     axis: {crank: [0, 0, 1], coupler: [0, 0, 1]}}\n"
                           "  - {name: C, type: revolute, between: [coupler, rocker], at: {coupler: [lBC, 0, 0], rocker: [lDC, 0, 0]},\n"
                           "     axis: {coupler: [0, 0, 1], rocker: [0, 0, 1]}}\n"
                           "  - {name: D, type: revolute, between: [ground, rocker], at: {ground: [lAD, 0, 0], rocker: [0, 0, 0]},\n"
                           "     axis: {ground: [0, 0, 1], rocker: [0, 0, 1]}}\n"
                           "seed: {A: 0.5, B: 0.5349, C: 0.8310, D: 1.8659}\n";
    const CliRun r = runCli("singularities " + file + " --set forward --sigma 0.05 --out " + dir + "/boxes.json");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("equations have rank"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("at the seed's assembly"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("write the mechanism without its redundant constraints, e.g. in equation form"), std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/boxes.json"));
    // In equation form, without a seed: no advice to write it in equation form.
    const std::string equations = dir + "/three-slider-redundant.yaml";
    std::ofstream(equations) << "name: three-slider-redundant\nvariables: {yA: [-2, 2], yB: [-2, 2], xC: [-2, 2]}\n"
                                "equations: [yA^2 + xC^2 = 1, yB^2 + xC^2 = 1, yA^2 - yB^2 = 0]\ninputs: [yA]\noutputs: [yB]\n";
    const CliRun e = runCli("singularities " + equations + " --set forward --sigma 0.05 --out " + dir + "/boxes.json");
    EXPECT_EQ(e.status, 2) << e.err;
    EXPECT_NE(e.err.find("its 3 equations have rank 2 at the assembly found: the singularity systems need independent "
                         "equations (remove the equations that follow from the others)"),
              std::string::npos) << e.err;
}
