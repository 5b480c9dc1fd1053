// The `singularis` command line: one subcommand per task of the book's methods.
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "Commands.h"
#include "singularis/mechanisms/InputError.h"

namespace
{
    const char *kUsage =
        "usage: singularis COMMAND [ARGS]\n"
        "commands:\n"
        "  check FILE.yaml                          validate a mechanism and print its summary\n"
        "  solve-config FILE.yaml --inputs n=v,...  [--seed n=v,...]  solve the position analysis (JSON)\n"
        "  plan PROBLEM.yaml --out PATH.json [--planner P] [--time-limit T] [--seed S] [--svg F]  singularity-free path\n"
        "  singularities FILE.yaml --set SET --sigma S --out BOXES.json [...]  box approximation of a singularity set\n"
        "  benchmark CONFIG.cfg|CONFIG.yaml [--plugin-dir DIR] [--run-count N] [--time-limit T]  planners through OMPL's Benchmark (.log)\n"
        "  competition PROBLEM_DIR --planners P[@SPACE],... --out DIR [...]  problems x planners, resumable\n"
        "  validity FILE.yaml [--coords n=v,...]    the file's validity checkers (collisions, box sets) at a configuration\n"
        "  wrench-slice HEXAPOD.yaml --axes A,B --range lo:hi,lo:hi --fix n=v,... --svg F  a slice as in Fig. 6.7\n"
        "  demo [--problem PROBLEM.yaml] [--out-dir DIR]  a singularity set, a path around it, an SVG of both\n";
}

int main(int argc, char **argv)
{
    using namespace singularis::apps;
    const std::map<std::string, int (*)(const std::vector<std::string> &)> commands = {
        {"check", &checkCommand},
        {"solve-config", &solveConfigCommand},
        {"plan", &planCommand},
        {"singularities", &singularitiesCommand},
        {"demo", &demoCommand},
        {"benchmark", &benchmarkCommand},
        {"competition", &competitionCommand},
        {"validity", &validityCommand},
        {"wrench-slice", &wrenchSliceCommand},
    };
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
    {
        std::cout << kUsage;
        return argc < 2 ? 2 : 0;
    }
    const auto command = commands.find(argv[1]);
    if (command == commands.end())
    {
        std::cerr << "singularis: unknown command '" << argv[1] << "'\n" << kUsage;
        return 2;
    }
    try
    {
        return command->second(std::vector<std::string>(argv + 2, argv + argc));
    }
    catch (const UsageError &e)
    {
        std::cerr << "singularis " << argv[1] << ": " << e.message << "\n";
        return 2;
    }
    catch (const singularis::mechanisms::InputError &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
    catch (const std::exception &e)
    {
        std::cerr << "singularis " << argv[1] << ": internal error: " << e.what() << "\n";
        return 1;
    }
}
