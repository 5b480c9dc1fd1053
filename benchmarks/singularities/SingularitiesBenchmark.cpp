// Cost of computing singularity sets with branch-and-prune (Algorithm 3.1) on the book's models:
// time, boxes, boxes/s and LPs/s for 1 and 2 threads. A driver rather than Google Benchmark,
// because one run takes seconds to minutes and is repeated once per thread count.
//
//   bench_singularities [--threads 1,2] [--filter TEXT] [--time-limit SECONDS]
//
// Reference (CuikSuite, 1 thread): sinusoid singular curve, sigma 0.05: 10.6 s; 3-RPR singular
// curve, sigma 0.1: 15.9 s (the CuikSuite's 3-RPR is a 2-DOF variant; ours has 3 DOF, so its
// forward set is a surface: the curve is the slice at a fixed platform angle).
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "singularis/mechanisms/BoxClustering.h"
#include "singularis/mechanisms/MechanismFile.h"
#include "singularis/mechanisms/SingularitySystem.h"
#include "singularis/solver/BranchAndPrune.h"

using namespace singularis;

namespace
{
    struct Case
    {
        std::string label;
        std::string model;
        mechanisms::SingularitySet set;
        double sigma;
        std::map<std::string, double> slice;  ///< fixed named coordinates
        double timeLimit;                     ///< 0: the command-line limit
    };

    std::vector<unsigned> parseThreads(const std::string &text)
    {
        std::vector<unsigned> threads;
        std::stringstream s(text);
        for (std::string item; std::getline(s, item, ',');)
            threads.push_back(static_cast<unsigned>(std::stoul(item)));
        return threads;
    }
}

int main(int argc, char **argv)
{
    std::vector<unsigned> threads = {1, 2};
    std::string filter;
    double timeLimit = 120.0;
    for (int i = 1; i + 1 < argc; i += 2)
    {
        const std::string flag = argv[i], value = argv[i + 1];
        if (flag == "--threads")
            threads = parseThreads(value);
        else if (flag == "--filter")
            filter = value;
        else if (flag == "--time-limit")
            timeLimit = std::stod(value);
        else
        {
            std::cerr << "usage: bench_singularities [--threads 1,2] [--filter TEXT] [--time-limit SECONDS]\n";
            return 2;
        }
    }

    using S = mechanisms::SingularitySet;
    const std::vector<Case> cases = {
        {"3-slider forward", "three-slider", S::Forward, 0.01, {}, 0},
        {"3-slider inverse", "three-slider", S::Inverse, 0.01, {}, 0},
        {"3-slider RI", "three-slider", S::RI, 0.01, {}, 0},
        {"3-slider IO", "three-slider", S::IO, 0.01, {}, 0},
        {"3-slider RPM", "three-slider", S::RPM, 0.01, {}, 0},
        {"3-slider IIM", "three-slider", S::IIM, 0.01, {}, 0},
        {"3-slider-unequal forward", "three-slider-unequal", S::Forward, 0.01, {}, 0},
        {"sinusoid forward curve", "sinusoid", S::Forward, 0.05, {}, 0},
        {"2-DOF RPM", "two-dof", S::RPM, 0.05, {}, 0},
        {"2-DOF IIM", "two-dof", S::IIM, 0.05, {}, 0},
        {"3-RPR forward, slice theta=0.5", "three-rpr", S::Forward, 0.1, {{"out.theta", 0.5}}, 0},
        {"3-RPR forward surface", "three-rpr", S::Forward, 0.1, {}, 0},
        {"3-RRR forward, slice theta8=0.3", "three-rrr", S::Forward, 0.05, {{"out.theta", 0.3}}, 0},
        {"3-RRR inverse, slice theta8=0.3", "three-rrr", S::Inverse, 0.05, {{"out.theta", 0.3}}, 0},
        {"3-RRR forward surface", "three-rrr", S::Forward, 0.05, {}, 0},
    };

    std::printf("%-34s %6s %3s %9s %10s %9s %11s %11s %8s %8s\n", "case", "sigma", "thr", "time_s", "processed",
                "solutions", "boxes/s", "LPs/s", "complete", "clusters");
    for (const Case &c : cases)
    {
        if (!filter.empty() && c.label.find(filter) == std::string::npos)
            continue;
        mechanisms::MechanismFile file =
            mechanisms::loadMechanismFile(std::string(SINGULARIS_MODELS_DIR) + "/" + c.model + ".yaml");
        mechanisms::checkMobility(file);
        mechanisms::SingularitySystemOptions systemOptions;
        systemOptions.extraEquations = file.formulation->fixingEquations(c.slice);
        const auto system = mechanisms::buildSingularitySystem(*file.formulation, c.set, systemOptions);
        for (const unsigned n : threads)
        {
            solver::BranchAndPruneOptions options;
            options.sigma = c.sigma;
            options.threads = n;
            options.timeLimit = c.timeLimit > 0 ? c.timeLimit : timeLimit;
            const solver::BoxSet boxes = solver::branchAndPrune(system.system, options);
            const solver::SolverStats &s = boxes.stats;
            const double t = std::max(s.timeSeconds, 1e-9);
            // Connected components over the configuration variables (e.g. the 8 RPM points of the 2-DOF).
            const std::size_t clusters = mechanisms::clusterBoxes(boxes.boxes, system.configurationVariables).size();
            std::printf("%-34s %6.3g %3u %9.3f %10ld %9ld %11.0f %11.0f %8s %8zu\n", c.label.c_str(), c.sigma, n,
                        s.timeSeconds, s.boxesProcessed, s.solutionBoxes, s.boxesProcessed / t, s.lpsSolved / t,
                        s.complete ? "yes" : "no", clusters);
            std::fflush(stdout);
        }
    }
    return 0;
}
