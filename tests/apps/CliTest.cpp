// End-to-end tests of the `singularis` command line.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../mechanisms/TestModels.h"
#include "CliRunner.h"

using singularis::test::CliRun;
using singularis::test::runCli;

TEST(Cli, CheckSucceedsOnEveryBundledModel)
{
    for (const auto &name : singularis::test::bundledModels())
    {
        const CliRun r = runCli("check " + singularis::test::modelPath(name));
        EXPECT_EQ(r.status, 0) << name << "\n" << r.err;
        EXPECT_NE(r.out.find("status: ok"), std::string::npos) << name << "\n" << r.out;
        EXPECT_NE(r.out.find("mobility: "), std::string::npos) << name;
    }
}

TEST(Cli, CheckWithoutAnAssemblyIsNotOk)
{
    // x² + y² = −1 has no real point: nothing verified the equations, so no "status: ok".
    const std::string file = (std::filesystem::temp_directory_path() / ("no-assembly-" + std::to_string(getpid()) + ".yaml")).string();
    std::ofstream(file) << "name: no-assembly\nvariables: {x: [-2, 2], y: [-2, 2]}\n"
                           "equations:\n  - x^2 + y^2 + 1 = 0\ninputs: [x]\n";
    const CliRun r = runCli("check " + file);
    std::filesystem::remove(file);
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("status: no assembly"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("status: ok"), std::string::npos) << r.out;
}

TEST(Cli, AnOpenChainWithoutLoopsOrOutputsIsCheckedAndSolved)
{
    // A pendulum: no loop and no output, so the velocity equation L has no row (its rank
    // reduction used to crash on the empty matrix).
    const std::string file = testing::TempDir() + "/pendulum.yaml";
    std::ofstream(file) << "name: pendulum\nkind: planar\nlinks: [ground, arm]\njoints:\n"
                           "  - {name: A, type: revolute, between: [ground, arm], at: {ground: [0, 0], arm: [0, 0]}, "
                           "actuated: true}\nseed: {A: 0.5}\n";
    const CliRun check = runCli("check " + file);
    EXPECT_EQ(check.status, 0) << check.out << check.err;
    EXPECT_NE(check.out.find("loops: 0\n"), std::string::npos) << check.out;
    EXPECT_NE(check.out.find("mobility: 1 "), std::string::npos) << check.out;
    EXPECT_NE(check.out.find("velocity equation L: 0 x 1"), std::string::npos) << check.out;
    EXPECT_NE(check.out.find("status: ok"), std::string::npos) << check.out;

    const CliRun solved = runCli("solve-config " + file + " --inputs A=0.3");
    EXPECT_EQ(solved.status, 0) << solved.out << solved.err;
    EXPECT_NE(solved.out.find("\"converged\": true"), std::string::npos) << solved.out;
    EXPECT_NE(solved.out.find("\"arm.c\": 0.95533648912"), std::string::npos) << solved.out;  // cos 0.3
    EXPECT_NE(solved.out.find("\"arm.s\": 0.29552020666"), std::string::npos) << solved.out;  // sin 0.3
}

TEST(Cli, WithoutASeedTheAssemblyIsNotADeadCentre)
{
    // A slider-crank (crank 1, rod 3, the slider actuated) with no seed: Newton from zero
    // coordinates lands on the dead centre A = 0, S = 4, where det(L_y) = 0 and no input can be
    // followed; the random starts find a nonsingular assembly instead.
    const std::string file = testing::TempDir() + "/slider-crank.yaml";
    std::ofstream(file) << "name: slider_crank\nconstants: {r: 1.0, l: 3.0}\nkind: planar\n"
                           "links: [ground, crank, rod, slider]\njoints:\n"
                           "  - {name: A, type: revolute, between: [ground, crank], at: {ground: [0, 0], crank: [0, 0]}}\n"
                           "  - {name: B, type: revolute, between: [crank, rod], at: {crank: [r, 0], rod: [0, 0]}}\n"
                           "  - {name: C, type: revolute, between: [rod, slider], at: {rod: [l, 0], slider: [0, 0]}}\n"
                           "  - {name: S, type: prismatic, between: [ground, slider], at: {ground: [0, 0], slider: [0, 0]}, "
                           "axis: {ground: [1, 0]}, actuated: true}\n";
    const CliRun check = runCli("check " + file);
    EXPECT_EQ(check.status, 0) << check.out << check.err;
    EXPECT_EQ(check.out.find("det(L_y) = 0,"), std::string::npos) << check.out;

    // S = 3.5: cos A = (r² + S² − l²) / (2 r S) = 0.6071.
    const CliRun solved = runCli("solve-config " + file + " --inputs S=3.5");
    ASSERT_EQ(solved.status, 0) << solved.out << solved.err;
    const nlohmann::json j = nlohmann::json::parse(solved.out);
    EXPECT_NEAR(std::cos(j["coordinates"]["A"].get<double>()), (1.0 + 3.5 * 3.5 - 9.0) / 7.0, 1e-9);
}

TEST(Cli, CheckPrintsTheThreeRRRNumbers)
{
    const CliRun r = runCli("check " + singularis::test::modelPath("three-rrr"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("equations: 11\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("variables: 14 "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("loops: 2\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("mobility: 3 "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("velocity equation L: 9 x 12"), std::string::npos) << r.out;
}

TEST(Cli, CheckPrintsTheDimensionOfAHexapodProblemsNavigationManifold)
{
    // Without pose constraints, (6.13) is 84 equations in 90 variables; the sphere task (6.19) adds
    // two parameters and six pose equations (n = 2), the sigma-free one five (n = 3).
    const std::pair<const char *, const char *> cases[] = {
        {"inria-left-hand", "84 equations in 90 variables"},
        {"hexacrane-sphere", "90 equations in 92 variables"},
        {"hexacrane-sphere-torsion", "89 equations in 92 variables"}};
    const char *dimensions[] = {"dimension 6\n", "dimension 2\n", "dimension 3\n"};
    for (int i = 0; i < 3; ++i)
    {
        const CliRun r = runCli("check " + singularis::test::modelPath(cases[i].first));
        ASSERT_EQ(r.status, 0) << r.err;
        const std::size_t line = r.out.find("navigation manifold: ");
        ASSERT_NE(line, std::string::npos) << r.out;
        const std::string text = r.out.substr(line, r.out.find('\n', line) + 1 - line);
        EXPECT_NE(text.find(cases[i].second), std::string::npos) << text;
        EXPECT_NE(text.find(dimensions[i]), std::string::npos) << text;
    }
}

TEST(Cli, SolveConfigPrintsTheThreeSliderConfigurationAsJson)
{
    const CliRun r = runCli("solve-config " + singularis::test::modelPath("three-slider-unequal") +
                      " --inputs yA=0.8 --seed yB=0.5,xC=0.5");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    // L1 = 1, L2 = 0.8, y_A = 0.8: x_C = 0.6, y_B = sqrt(0.64 − 0.36).
    const double xC = 0.6, yB = std::sqrt(0.28);
    EXPECT_NEAR(j["coordinates"]["yA"].get<double>(), 0.8, 1e-12);
    EXPECT_NEAR(j["coordinates"]["xC"].get<double>(), xC, 1e-10);
    EXPECT_NEAR(j["output"]["yB"].get<double>(), yB, 1e-10);
    EXPECT_LT(j["residual"].get<double>(), 1e-10);
    EXPECT_NEAR(j["det_Ly"].get<double>(), -4 * xC * yB, 1e-9);
    EXPECT_NEAR(j["det_Lz"].get<double>(), 4 * 0.8 * xC, 1e-9);
}

TEST(Cli, NamedValuesMayUseTheFilesConstants)
{
    // four-bar: lAB = 1, lBC = 3.5; the crank angle written with them is the same input.
    const CliRun plain = runCli("solve-config " + singularis::test::modelPath("four-bar") + " --inputs A=pi/3");
    const CliRun named = runCli("solve-config " + singularis::test::modelPath("four-bar") + " --inputs 'A=lBC*pi/(3*lBC*lAB)'");
    ASSERT_EQ(plain.status, 0) << plain.err;
    ASSERT_EQ(named.status, 0) << named.err;
    EXPECT_EQ(nlohmann::json::parse(named.out), nlohmann::json::parse(plain.out));
    const CliRun unknown = runCli("solve-config " + singularis::test::modelPath("four-bar") + " --inputs A=lXY");
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.err.find("expected a finite number for 'A', got 'lXY': unknown symbol 'lXY'"), std::string::npos) << unknown.err;
    // Spaces around a name are not part of it.
    const CliRun spaced = runCli("solve-config " + singularis::test::modelPath("four-bar") + " --inputs ' A = pi/3'");
    ASSERT_EQ(spaced.status, 0) << spaced.err;
    EXPECT_EQ(nlohmann::json::parse(spaced.out), nlohmann::json::parse(plain.out));
}

TEST(Cli, MoreInputsThanDegreesOfFreedomThatNewtonCannotMeetAreAUsageError)
{
    // The four-bar has one degree of freedom: A and D together are met only where they agree.
    const CliRun r = runCli("solve-config " + singularis::test::modelPath("four-bar") + " --inputs A=0.5,D=0.3");
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("2 coordinates are given in --inputs for the 1 degree(s) of freedom of four-bar"),
              std::string::npos)
        << r.err;
}

TEST(Cli, AMechanismCommandOnAHexapodFileSaysWhatItIs)
{
    const CliRun r = runCli("solve-config " + singularis::test::modelPath("hexacrane-sphere"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("hexacrane-sphere.yaml:24:1: this is a hexapod file"), std::string::npos) << r.err;
}

TEST(Cli, ASeedAtASingularityOfTheCSpaceGivesTheMobilityAroundIt)
{
    // At (0, 0, 1) rank Phi_q is 1: the file was refused as "mobility 2 ... under-actuated".
    const std::string file = std::string(SINGULARIS_TEST_DATA_DIR) + "/three-slider-bifurcation-seed.yaml";
    const CliRun r = runCli("check " + file);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("mobility: 1\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("rank Phi_q is 1 there and 2 at assemblies near it"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("velocity equation L: 2 x 3"), std::string::npos) << r.out;
    // singularities accepts it too: the six singular configurations of the bundled file.
    const std::string out = (std::filesystem::path(testing::TempDir()) / ("bifurcation-seed-" + std::to_string(getpid()) + ".json")).string();
    const CliRun s = runCli("singularities " + file + " --set forward --sigma 0.05 --quiet --out " + out + " --points " +
                            out + ".points");
    ASSERT_EQ(s.status, 0) << s.err;
    EXPECT_EQ(nlohmann::json::parse(singularis::test::readText(out + ".points"))["points"].size(), 6u);
    // The bundled file, seeded off the crossing, has no such note.
    EXPECT_EQ(runCli("check " + singularis::test::modelPath("three-slider")).out.find("note:"), std::string::npos);
}

TEST(Cli, SolveConfigReportsUnreachableInputs)
{
    // |y_A| > L1: no assembly.
    const CliRun r = runCli("solve-config " + singularis::test::modelPath("three-slider") + " --inputs yA=1.5");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("did not converge"), std::string::npos) << r.err;
    EXPECT_FALSE(nlohmann::json::parse(r.out)["converged"].get<bool>());
}

TEST(Cli, BadCommandLinesExitWithCode2)
{
    EXPECT_EQ(runCli("").status, 2);
    EXPECT_EQ(runCli("frobnicate").status, 2);
    const CliRun r = runCli("solve-config " + singularis::test::modelPath("three-slider") + " --inputs yA");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("expected name=value"), std::string::npos) << r.err;
    for (const std::string inputs : {"yA=0.5,", "yA=0.5,,xC=0.1", ",yA=0.5"})  // an empty item anywhere
    {
        const CliRun empty = runCli("solve-config " + singularis::test::modelPath("three-slider") + " --inputs " + inputs);
        EXPECT_EQ(empty.status, 2) << inputs;
        EXPECT_NE(empty.err.find("expected name=value, got an empty item in '" + inputs + "'"), std::string::npos)
            << empty.err;
    }
    const CliRun unknown = runCli("solve-config " + singularis::test::modelPath("three-slider") + " --inputs qq=1");
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.err.find("'qq' is not a named coordinate"), std::string::npos) << unknown.err;
}

TEST(Cli, BadInputFilesGiveFileLineColumnAndExitCode2)
{
    const std::string dir = std::string(SINGULARIS_TEST_DATA_DIR) + "/bad";
    int files = 0;
    for (const auto &entry : std::filesystem::directory_iterator(dir))
    {
        const std::string path = entry.path().string();
        const CliRun r = runCli("check " + path);
        EXPECT_EQ(r.status, 2) << path << "\n" << r.err;
        // One line: FILE:LINE:COLUMN: message
        EXPECT_EQ(r.err.rfind(path + ":", 0), 0u) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_TRUE(r.out.empty());
        ++files;
    }
    EXPECT_GE(files, 12);
}
