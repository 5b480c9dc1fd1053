// End-to-end: `singularis benchmark` on the sinusoid (Sect. 5.4), the log converted by OMPL's
// statistics script (Debian ompl-demos) and the SQLite db read back with python3's sqlite3.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "CliRunner.h"

using singularis::test::readText;
using singularis::test::runCli;

namespace fs = std::filesystem;

namespace
{
    /** A fresh folder for one test. */
    std::string folder(const std::string &name)
    {
        const std::string path = testing::TempDir() + "/singularis_bench_" + name + "_" + std::to_string(getpid());
        fs::remove_all(path);
        fs::create_directories(path);
        return path;
    }

    std::string shell(const std::string &command)
    {
        return singularis::test::runShell(command).out;
    }

    /** The answer of one SQL query, one row a line, columns separated by '|'. */
    std::string sql(const std::string &db, const std::string &query)
    {
        return shell("python3 -c \"import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); "
                     "[print('|'.join(map(str,r))) for r in c.execute(sys.argv[2])]\" '" + db + "' \"" + query + "\"");
    }

    const std::string kWorld = std::string(SINGULARIS_MODELS_DIR) + "/sinusoid-plan.yaml";
}

TEST(BenchmarkCli, SinusoidLogBecomesAPlannerArenaDbWithTheExtraProperties)
{
    const std::string dir = folder("db");
    std::ofstream(dir + "/sine.cfg") << "[problem]\nname = sine\nworld = " << kWorld
                                     << "\nstatespace = atlas\n[benchmark]\ntime_limit = 1\nrun_count = 2\noutput = "
                                     << dir << "/sine.log\n[planner]\natlas_astar=\natlas_gbf=\nrrtconnect=\n"
                                        "example_trrt=\nexample_trrt.name=plugin_trrt\n";
    const auto run = runCli("benchmark " + dir + "/sine.cfg --plugin-dir " + SINGULARIS_EXAMPLE_PLUGIN_DIR);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.err.find("benchmark: sine@projected geometric_AtlasAStar run 2/2: solved"), std::string::npos) << run.err;
    ASSERT_TRUE(fs::exists(dir + "/sine-projected.log"));
    ASSERT_TRUE(fs::exists(dir + "/sine-atlas.log"));

    const std::string db = dir + "/sine.db";
    shell("ompl_benchmark_statistics " + dir + "/sine-projected.log " + dir + "/sine-atlas.log -d " + db + " 2>&1");
    ASSERT_TRUE(fs::exists(db));
    // Planner Arena's schema.
    EXPECT_EQ(sql(db, "SELECT name FROM sqlite_master WHERE type='table' AND name NOT LIKE 'sqlite_%' ORDER BY name"),
              "enums\nexperiments\nplannerConfigs\nprogress\nruns\n");
    EXPECT_EQ(sql(db, "SELECT name, runcount FROM experiments ORDER BY name"), "sine@atlas|2\nsine@projected|2\n");
    EXPECT_EQ(sql(db, "SELECT e.name, p.name, COUNT(*) FROM runs r JOIN experiments e ON r.experimentid = e.id "
                      "JOIN plannerConfigs p ON r.plannerid = p.id GROUP BY e.name, p.name ORDER BY e.name, p.name"),
              "sine@atlas|geometric_RRTConnect|2\nsine@atlas|geometric_plugin_trrt|2\n"
              "sine@projected|geometric_AtlasAStar|2\nsine@projected|geometric_AtlasGBF|2\n");
    // The extra properties are columns; our planners solve every run with a verified path that
    // keeps |det L_y| >= 1/b_max = 1/12, and F = 0 to Newton's tolerance.
    EXPECT_EQ(sql(db, "SELECT p.name, SUM(solved), SUM(path_verified), SUM(no_path_proved), MIN(charts) > 10, "
                      "MIN(min_abs_det_Ly) >= 1.0/12, MAX(residual_max) < 1e-8 FROM runs r JOIN plannerConfigs p "
                      "ON r.plannerid = p.id WHERE p.name LIKE '%Atlas%' GROUP BY p.name ORDER BY p.name"),
              "geometric_AtlasAStar|2|2|0|1|1|1\ngeometric_AtlasGBF|2|2|0|1|1|1\n");
    // Inside OMPL's run time: the planner's own solve(), and inside that its search.
    EXPECT_EQ(sql(db, "SELECT p.name, SUM(search_time > 0 AND search_time < solve_time AND solve_time <= time) "
                      "FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id WHERE p.name LIKE '%Atlas%' "
                      "GROUP BY p.name ORDER BY p.name"),
              "geometric_AtlasAStar|2\ngeometric_AtlasGBF|2\n");
    // The property is 0 for runs without an exact solution.
    EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM runs WHERE status <> 6 AND path_verified = 1"), "0\n");
}

TEST(BenchmarkCli, YamlTwinRunsAndBadConfigsFailBeforeAnyRunWithoutOutput)
{
    const std::string dir = folder("yaml");
    std::ofstream(dir + "/sine.yaml") << "problem: {world: " << kWorld << "}\nbenchmark: {time_limit: 1, run_count: 1, output: "
                                      << dir << "/twin.log}\nplanner: [atlas_astar]\n";
    const auto twin = runCli("benchmark " + dir + "/sine.yaml --quiet");
    ASSERT_EQ(twin.status, 0) << twin.err;
    EXPECT_TRUE(twin.err.empty()) << twin.err;
    EXPECT_NE(readText(dir + "/twin.log").find("1 runs per planner"), std::string::npos);
    EXPECT_EQ(readText(dir + "/twin.log").rfind("OMPL version 1.5.2\n", 0), 0u);  // Debian's OMPL_VERSION is empty

    std::ofstream(dir + "/bad.cfg") << "[problem]\nworld = " << kWorld << "\n[benchmark]\noutput = " << dir
                                    << "/bad.log\n[planner]\natlas_astar=\nrrtconnect=\nrrtconnect.rnage = 2\n";
    const auto bad = runCli("benchmark " + dir + "/bad.cfg");
    EXPECT_EQ(bad.status, 2);
    EXPECT_EQ(bad.err, dir + "/bad.cfg:8:1: planner RRTConnect has no parameter 'rnage'\n");
    EXPECT_FALSE(fs::exists(dir + "/bad.log"));
    for (const auto &entry : fs::directory_iterator(dir))
        EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();

    const auto missing = runCli("benchmark " + dir + "/none.cfg");
    EXPECT_EQ(missing.status, 2);
    EXPECT_EQ(missing.err, dir + "/none.cfg: cannot read the file\n");
}

TEST(BenchmarkCli, CompetitionSkipsFinishedRunsWhenResumed)
{
    const std::string dir = folder("competition");
    fs::create_directories(dir + "/problems");
    fs::copy_file(kWorld, dir + "/problems/sinusoid-plan.yaml");
    // A mechanism without a `planning:` section is not a problem: skipped. So is a hexapod
    // problem, planned by `plan` only (it made the whole competition fail).
    fs::copy_file(std::string(SINGULARIS_MODELS_DIR) + "/sinusoid.yaml", dir + "/problems/sinusoid.yaml");
    fs::copy_file(std::string(SINGULARIS_MODELS_DIR) + "/hexacrane-sphere.yaml", dir + "/problems/hexacrane-sphere.yaml");
    const std::string command = "competition " + dir + "/problems --planners atlas_astar,rrtconnect@atlas --run-count 1 "
                                "--time-limit 1 --out " + dir + "/out";
    {
        // --out naming a file, not a folder: a usage error, not an internal one.
        std::ofstream(dir + "/a-file") << "x\n";
        const auto r = runCli("competition " + dir + "/problems --planners atlas_astar --run-count 1 --out " + dir + "/a-file");
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find("exists and is not a folder"), std::string::npos) << r.err;
        // --out below a file: the folder cannot be made.
        const auto below = runCli("competition " + dir + "/problems --planners atlas_astar --run-count 1 --out " + dir +
                                  "/a-file/out");
        EXPECT_EQ(below.status, 2) << below.err;
        EXPECT_NE(below.err.find("cannot create the folder '" + dir + "/a-file/out'"), std::string::npos) << below.err;
    }
    const auto first = runCli(command);
    ASSERT_EQ(first.status, 0) << first.err;
    EXPECT_NE(first.err.find("1 hexapod problem(s) in '" + dir + "/problems' skipped"), std::string::npos) << first.err;
    const std::string a = dir + "/out/sinusoid-plan@projected@atlas_astar.log";
    const std::string b = dir + "/out/sinusoid-plan@atlas@RRTConnect.log";
    ASSERT_TRUE(fs::exists(a));
    ASSERT_TRUE(fs::exists(b));
    // One Planner Arena db of every log and the ranked table, printed too.
    long logs = 0;
    for (const auto &entry : fs::directory_iterator(dir + "/out"))
        logs += entry.path().extension() == ".log";
    EXPECT_EQ(logs, 2);
    EXPECT_TRUE(fs::exists(dir + "/out/competition.db"));
    const std::string ranking = readText(dir + "/out/ranking.md");
    EXPECT_NE(ranking.find("AtlasAStar"), std::string::npos) << ranking;
    EXPECT_NE(ranking.find("RRTConnect"), std::string::npos) << ranking;
    EXPECT_NE(first.out.find(ranking), std::string::npos) << first.out;
    // An interrupted competition: one log is missing; resuming redoes only that one.
    const std::string kept = readText(a);
    fs::remove(b);
    const auto second = runCli(command + " --no-report");
    ASSERT_EQ(second.status, 0) << second.err;
    EXPECT_NE(second.err.find(a + " exists, skipped"), std::string::npos) << second.err;
    EXPECT_EQ(readText(a), kept);
    EXPECT_TRUE(fs::exists(b));
    EXPECT_EQ(second.out.find("AtlasAStar"), std::string::npos) << second.out;
    EXPECT_NE(second.out.find("RRTConnect"), std::string::npos) << second.out;
    // A log cut short (a killed run) is run again, not kept; OMPL's statistics script looped for
    // ever on it.
    const std::string whole = readText(b);
    std::ofstream(b) << whole.substr(0, whole.size() / 2);
    const auto third = runCli(command);
    ASSERT_EQ(third.status, 0) << third.err;
    EXPECT_NE(third.err.find(b + " is incomplete, run again"), std::string::npos) << third.err;
    EXPECT_EQ(readText(b).substr(readText(b).size() - 2), ".\n");
    // Other settings would mix two budgets in one ranking: refused, and nothing is run.
    const std::string base = "competition " + dir + "/problems --planners atlas_astar,RRTConnect@atlas --out " + dir + "/out";
    for (const std::string other : {" --run-count 2 --time-limit 1", " --run-count 1 --time-limit 1 --seed 9"})
    {
        const auto mixed = runCli(base + other);
        EXPECT_EQ(mixed.status, 2) << mixed.err;
        EXPECT_NE(mixed.err.find("was run with other settings (1 runs, 1.000000 s, seed 1)"), std::string::npos) << mixed.err;
    }
    const auto longer = runCli("competition " + dir + "/problems --planners atlas_astar --run-count 1 --time-limit 2 --out " +
                               dir + "/out");
    EXPECT_EQ(longer.status, 2) << longer.err;
    EXPECT_EQ(readText(a), kept);
}

TEST(BenchmarkCli, CountsSeedsAndListsAreCheckedBeforeAnyRun)
{
    const std::string dir = folder("checks");
    fs::create_directories(dir + "/problems");
    fs::copy_file(kWorld, dir + "/problems/sinusoid-plan.yaml");
    std::ofstream(dir + "/sine.cfg") << "[problem]\nworld = " << kWorld << "\n[benchmark]\ntime_limit = 1\nrun_count = 1\noutput = "
                                     << dir << "/sine.log\n[planner]\natlas_gbf=\n";
    const std::string competition = "competition " + dir + "/problems --out " + dir + "/out --time-limit 1 ";
    struct Case
    {
        std::string arguments, message;
    };
    // An unsigned option took -1 for 4294967295 runs (a hang) or seeds; seed 0 was random.
    const Case cases[] = {
        {"benchmark " + dir + "/sine.cfg --run-count -1", "--run-count must be an integer from 1 to 4294967295, not -1"},
        {"benchmark " + dir + "/sine.cfg --run-count 0", "--run-count must be an integer from 1 to 4294967295, not 0"},
        {"benchmark " + dir + "/sine.cfg --time-limit inf", "--time-limit must be a positive, finite number of seconds"},
        {"competition " + dir + "/problems --out " + dir + "/out --planners atlas_gbf --time-limit 0",
         "--time-limit must be a positive, finite number of seconds"},
        {competition + "--planners atlas_gbf --run-count -1", "--run-count must be an integer from 1 to 4294967295, not -1"},
        {competition + "--planners atlas_gbf --seed 0", "--seed must be an integer from 1 to 4294967295, not 0"},
        {competition + "--planners atlas_gbf --seed -1", "--seed must be an integer from 1 to 4294967295, not -1"},
        {"plan " + kWorld + " --seed -1 --out " + dir + "/p.json", "--seed must be an integer from 1 to 4294967295, not -1"},
        {competition + "--planners ''", "--planners is empty"},
        {competition + "--planners atlas_gbf,,RRTConnect", "--planners has an empty item in 'atlas_gbf,,RRTConnect'"},
        {competition + "--planners atlas_gbf,", "--planners has an empty item in 'atlas_gbf,'"},
        {competition + "--planners RRTConnect@atlas,atlas_gbf,RRTConnect@atlas", "--planners gives 'RRTConnect@atlas' twice"},
        // A folder or an empty name as the log: several spaces wrote FOLDER-SPACE.log beside it.
        {"benchmark " + dir + "/sine.cfg --output " + dir, "cannot write the log '" + dir + "': it is a folder"},
        {"benchmark " + dir + "/sine.cfg --output ''", "--output needs a log file name"},
    };
    for (const Case &c : cases)
    {
        const auto r = runCli(c.arguments);
        EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.arguments << "\n" << r.err;
    }
    // A start the config overrides is told at the override, not at the world's start.
    std::ofstream(dir + "/start.cfg") << "[problem]\nworld = " << kWorld << "\nstart.q2 = 99\n[planner]\natlas_gbf=\n";
    const auto start = runCli("benchmark " + dir + "/start.cfg");
    EXPECT_EQ(start.status, 2);
    EXPECT_EQ(start.err, dir + "/start.cfg:3:1: the start configuration has q2 = 99, outside its range [-5, 5] (with q2 given "
                                "here; at " + kWorld + ":17:10)\n");
    // Values OMPL would replace at setup, truncate or never meet: errors at their line.
    for (const auto &[line, message] :
         {std::pair<std::string, std::string>{"rrtconnect=\nrrtconnect.range = -5", "planner RRTConnect's 'range' must lie in its range 0. to 10000., not -5"},
          {"prm=\nprm.max_nearest_neighbors = 2.7", "planner PRM would take 2 for 'max_nearest_neighbors', not '2.7'"},
          {"rrt=\nrrt.goal_bias = 2", "planner RRT's 'goal_bias' must lie in its range 0. to 1., not 2"}})
    {
        std::ofstream(dir + "/param.cfg") << "[problem]\nworld = " << kWorld << "\n[planner]\n" << line << "\n";
        const auto r = runCli("benchmark " + dir + "/param.cfg");
        EXPECT_EQ(r.status, 2) << line;
        EXPECT_EQ(r.err, dir + "/param.cfg:5:1: " + message + "\n") << line;
    }
    // Folders for files are told as such.
    std::ofstream(dir + "/folder-world.cfg") << "[problem]\nworld = " << dir << "\n[planner]\nrrtconnect=\n";
    const auto folderWorld = runCli("benchmark " + dir + "/folder-world.cfg");
    EXPECT_EQ(folderWorld.status, 2);
    EXPECT_NE(folderWorld.err.find(") is a folder, not a YAML problem file"), std::string::npos) << folderWorld.err;
    fs::create_directories(dir + "/folder.cfg");
    const auto folderConfig = runCli("benchmark " + dir + "/folder.cfg");
    EXPECT_EQ(folderConfig.status, 2);
    EXPECT_EQ(folderConfig.err, dir + "/folder.cfg: is a folder, not a benchmark config (.cfg or .yaml)\n");
    // A state space given twice ran each planner twice in one experiment.
    std::ofstream(dir + "/twice.cfg") << "[problem]\nworld = " << kWorld << "\nstatespace = atlas, atlas\n[planner]\nrrtconnect=\n";
    const auto twice = runCli("benchmark " + dir + "/twice.cfg");
    EXPECT_EQ(twice.status, 2);
    EXPECT_EQ(twice.err, dir + "/twice.cfg:3:1: state space 'atlas' is given twice\n");
    EXPECT_FALSE(fs::exists(dir + "/out"));
    EXPECT_FALSE(fs::exists(dir + "/sine.log"));
    EXPECT_FALSE(fs::exists(dir + "/p.json"));
}

TEST(BenchmarkCli, APlannerRunsWithTheObjectiveItWouldHaveAlone)
{
    // BITstar's setup puts a path-length objective that no path satisfies on the problem that all
    // the experiment's planners share; PRM, set up after it, then optimised for its whole time
    // (the full limit instead of a few hundredths of a second on the sinusoid).
    const std::string dir = folder("objective");
    std::ofstream(dir + "/order.cfg") << "[problem]\nworld = " << kWorld << "\nstatespace = projected\n[benchmark]\n"
                                         "time_limit = 20\nrun_count = 1\nsimplify = false\noutput = " << dir
                                      << "/order.log\n[planner]\nbitstar=\nprm=\n";
    const auto r = runCli("benchmark " + dir + "/order.cfg --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string db = dir + "/order.db";
    shell("ompl_benchmark_statistics " + dir + "/order.log -d " + db + " 2>&1");
    const std::string prm = sql(db, "SELECT r.solved, r.time < 10 FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
                                    "WHERE p.name = 'geometric_PRM'");
    EXPECT_EQ(prm, "1|1\n");
}

TEST(BenchmarkCli, BundledSinusoidConfigAndTwinGiveLogsTheReportTurnsIntoATable)
{
    const std::string dir = folder("bundled");
    for (const std::string twin : {"cfg", "yaml"})
    {
        const auto run = runCli("benchmark " + std::string(SINGULARIS_CONFIGS_DIR) + "/sinusoid." + twin +
                                " --run-count 1 --time-limit 1 --quiet --output " + dir + "/" + twin + ".log");
        ASSERT_EQ(run.status, 0) << run.err;
    }
    const std::string logs = dir + "/cfg-atlas.log " + dir + "/cfg-projected.log " + dir + "/yaml-atlas.log " + dir +
                             "/yaml-projected.log";
    shell(std::string(SINGULARIS_REPORT_SCRIPT) + " " + logs + " --db " + dir + "/all.db --markdown " + dir +
          "/table.md --plots " + dir + "/plots --rank 2>&1");
    EXPECT_EQ(sql(dir + "/all.db", "SELECT name, COUNT(*) FROM experiments GROUP BY name ORDER BY name"),
              "sinusoid@atlas|2\nsinusoid@projected|2\n");
    EXPECT_EQ(sql(dir + "/all.db", "SELECT COUNT(*), SUM(p.name LIKE '%Atlas%' AND path_verified = 1) FROM runs r "
                                   "JOIN plannerConfigs p ON r.plannerid = p.id"),
              "24|4\n");  // 12 planner instances x 2 configs; our planners' 4 runs verified
    const std::string table = readText(dir + "/table.md");
    EXPECT_NE(table.find("| sinusoid@projected | AtlasAStar | 2/2 (100 %) | 2/2 |"), std::string::npos) << table;
    EXPECT_NE(table.find("| rank | planner@space |"), std::string::npos) << table;
    EXPECT_TRUE(fs::exists(dir + "/plots/sinusoid-atlas.png"));
    EXPECT_TRUE(fs::exists(dir + "/plots/sinusoid-projected.png"));
}

TEST(BenchmarkCli, SavesTheShortestPathOfEachPlannerFromStartToGoal)
{
    const std::string dir = folder("paths");
    std::ofstream(dir + "/p.cfg") << "[problem]\nworld = " << kWorld << "\n[benchmark]\ntime_limit = 1\nrun_count = 2\n"
                                  << "save_paths = shortest\noutput = " << dir << "/p.log\n[planner]\natlas_astar=\n";
    ASSERT_EQ(runCli("benchmark " + dir + "/p.cfg --quiet").status, 0);
    std::vector<fs::path> files;
    for (const auto &entry : fs::directory_iterator(dir + "/p.paths"))
        files.push_back(entry.path());
    ASSERT_EQ(files.size(), 1u);  // two runs, one planner: the shortest only
    std::ifstream in(files[0]);
    std::vector<std::vector<double>> states;
    for (std::string line; std::getline(in, line);)
    {
        std::istringstream values(line);
        states.emplace_back(std::istream_iterator<double>(values), std::istream_iterator<double>());
        ASSERT_EQ(states.back().size(), 4u) << line;  // q1, q2, q3, b
    }
    ASSERT_GT(states.size(), 100u);
    EXPECT_NEAR(states.front()[1], -4.325, 1e-9);
    EXPECT_NEAR(states.back()[1], 4.325, 1e-9);
    for (const auto &x : states)  // on the sinusoid: q1 = α cos(β (q2² + q3²))
        EXPECT_NEAR(x[0], 0.5 * std::cos(0.25 * (x[1] * x[1] + x[2] * x[2])), 1e-8);
    // No state twice in a row: the atlas path is dense already, and OMPL's interpolation of it
    // repeated every state.
    for (std::size_t i = 1; i < states.size(); ++i)
        EXPECT_NE(states[i], states[i - 1]) << "state " << i;
}
