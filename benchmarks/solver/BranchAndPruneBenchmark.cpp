// Algorithm 3.1 on the C-spaces of bundled models, with 1 and 2 threads. Each case runs once
// (a run takes from milliseconds to about a minute) under a time limit; the counters give the
// boxes processed, the LPs solved, their rates and the process CPU time, which stays meaningful
// on a loaded machine. CUIK Suite references (1 thread, Sect. 3.3): four-bar C-space σ = 0.05:
// 1.9 s; double butterfly fixed 0.26 s, mobile 16.8 s; five-bar C-space σ = 0.05: 167 s;
// Gough-Stewart forward kinematics of Dietmaier's 40-posture geometry: 250 s; the singular curve
// of its 2-DOF 3-RPR (examples/SingFree/3RPR_sing.cuik, here three-rpr-cuik-singular.yaml)
// σ = 0.1: 15.9 s.
#include <algorithm>
#include <ctime>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "singularis/mechanisms/BoxClustering.h"
#include "singularis/mechanisms/MechanismFile.h"
#include "singularis/solver/BranchAndPrune.h"
#include "singularis/solver/Newton.h"

using namespace singularis;

namespace
{
    /** The model's Φ = 0, with the named variables fixed at their seed values. */
    solver::System cspace(const std::string &name, const std::vector<std::string> &fixed)
    {
        const auto file = mechanisms::loadMechanismFile(std::string(SINGULARIS_MODELS_DIR) + "/" + name + ".yaml");
        solver::System system = file.formulation->system();
        for (const auto &v : fixed)
            system.addEquation(solver::Expression::variable(system.variableIndex(v)) - file.seed.at(v), "fix " + v);
        return system;
    }

    /** Isolated solutions: the clusters of solution boxes, those holding a Newton-certified box,
        and the distinct roots (residual ≤ 1e-10, at least 1e-6 apart) that Newton reaches from the
        centre of each cluster's central box. */
    void countRoots(benchmark::State &state, const solver::System &system, const solver::BoxSet &result)
    {
        const auto clusters = mechanisms::clusterBoxes(result.boxes, static_cast<int>(system.numVariables()));
        std::vector<Eigen::VectorXd> roots;
        double worst = 0.0;
        long certified = 0;
        for (const auto &c : clusters)
        {
            certified += std::any_of(c.boxes.begin(), c.boxes.end(),
                                     [&](int b) { return result.boxes[static_cast<std::size_t>(b)].certified; });
            const solver::Box &box = result.boxes[static_cast<std::size_t>(c.centralBox)].box;
            Eigen::VectorXd x(static_cast<Eigen::Index>(box.size()));
            for (std::size_t i = 0; i < box.size(); ++i)
                x[static_cast<Eigen::Index>(i)] = box[i].mid();
            const solver::NewtonResult r = solver::newtonSolve(system, x);
            if (!r.converged)
                continue;
            worst = std::max(worst, r.residual);
            if (std::none_of(roots.begin(), roots.end(), [&](const Eigen::VectorXd &y) { return (y - x).norm() < 1e-6; }))
                roots.push_back(x);
        }
        state.counters["clusters"] = static_cast<double>(clusters.size());
        state.counters["certified_clusters"] = static_cast<double>(certified);
        state.counters["roots"] = static_cast<double>(roots.size());
        state.counters["max_residual"] = worst;
    }

    solver::BoxSet solve(benchmark::State &state, const solver::System &system, double sigma, double timeLimit)
    {
        solver::BranchAndPruneOptions options;
        options.sigma = sigma;
        options.threads = static_cast<unsigned>(state.range(0));
        options.timeLimit = timeLimit;
        solver::BoxSet result;
        const std::clock_t start = std::clock();
        for (auto _ : state)
            result = solver::branchAndPrune(system, options);
        const double cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
        const auto &s = result.stats;
        state.counters["boxes"] = static_cast<double>(s.boxesProcessed);
        state.counters["solutions"] = static_cast<double>(s.solutionBoxes);
        state.counters["certified"] = static_cast<double>(s.certifiedBoxes);
        state.counters["LPs"] = static_cast<double>(s.lpsSolved);
        state.counters["boxes/s"] = static_cast<double>(s.boxesProcessed) / s.timeSeconds;
        state.counters["LPs/s"] = static_cast<double>(s.lpsSolved) / s.timeSeconds;
        state.counters["iter/LP"] = s.lpsSolved > 0 ? static_cast<double>(s.lpIterations) / static_cast<double>(s.lpsSolved) : 0.0;
        state.counters["cpu_s"] = cpu;
        state.counters["complete"] = s.complete ? 1.0 : 0.0;
        return result;
    }

    /** The CuikSuite's hand-written 3-RPR singular curve: its C-space is the curve. */
    void threeRprCuikSingular(benchmark::State &state)
    {
        const auto file = mechanisms::loadMechanismFile(std::string(SINGULARIS_SOLVER_BENCHMARKS_DIR) +
                                                        "/three-rpr-cuik-singular.yaml");
        solve(state, file.formulation->system(), 0.1, 120.0);
    }

    void fourBar(benchmark::State &state)
    {
        solve(state, cspace("four-bar", {}), 0.05, 60.0);
    }

    void fiveBar(benchmark::State &state)
    {
        solve(state, cspace("five-bar", {}), 0.05, 120.0);
    }

    /** All three inputs fixed: the isolated assembly modes. */
    void doubleButterflyFixed(benchmark::State &state)
    {
        solve(state, cspace("double-butterfly", {"l5", "l7", "th7"}), 0.05, 60.0);
    }

    /** Bar lengths fixed, th7 free: the one-dimensional C-space. */
    void doubleButterflyMobile(benchmark::State &state)
    {
        solve(state, cspace("double-butterfly", {"l5", "l7"}), 0.05, 120.0);
    }

    /** Forward kinematics of a general Gough-Stewart platform with 40 real assembly modes
        (Dietmaier 1998): the counters clusters and roots must both be 40. */
    void goughStewartDietmaier(benchmark::State &state)
    {
        const solver::System system = cspace("gough-stewart-dietmaier", {});
        countRoots(state, system, solve(state, system, 1e-4, 600.0));
    }
}

BENCHMARK(fourBar)->Name("BranchAndPrune/FourBarCSpace")->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(doubleButterflyFixed)->Name("BranchAndPrune/DoubleButterflyFixed")->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(doubleButterflyMobile)->Name("BranchAndPrune/DoubleButterflyMobile")->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(goughStewartDietmaier)->Name("BranchAndPrune/GoughStewartDietmaier")->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(threeRprCuikSingular)->Name("BranchAndPrune/ThreeRprCuikSingularCurve")->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(fiveBar)->Name("BranchAndPrune/FiveBarCSpace")->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
