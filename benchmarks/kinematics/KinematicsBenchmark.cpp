// Cost of the primitives every solver and planner calls in its inner loop: Φ, its Jacobian, L(q),
// the velocity analysis (determinants, smallest singular values), and a forward-kinematics Newton
// solve, on bundled models.
#include <benchmark/benchmark.h>

#include "singularis/mechanisms/Kinematics.h"
#include "singularis/mechanisms/MechanismFile.h"

using namespace singularis;

namespace
{
    struct Model
    {
        mechanisms::MechanismFile file;
        Eigen::VectorXd q;
    };

    const Model &model(const std::string &name)
    {
        static std::map<std::string, Model> cache;
        auto it = cache.find(name);
        if (it == cache.end())
        {
            Model m{mechanisms::loadMechanismFile(std::string(SINGULARIS_MODELS_DIR) + "/" + name + ".yaml"), {}};
            m.q = mechanisms::findAssembly(*m.file.formulation, m.file.seed).q;
            it = cache.emplace(name, std::move(m)).first;
        }
        return it->second;
    }

    void evaluatePhi(benchmark::State &state, const std::string &name)
    {
        const Model &m = model(name);
        Eigen::VectorXd f(m.file.formulation->system().numEquations());
        for (auto _ : state)
        {
            m.file.formulation->system().evaluate(m.q, f);
            benchmark::DoNotOptimize(f.data());
        }
    }

    void evaluateJacobian(benchmark::State &state, const std::string &name)
    {
        const Model &m = model(name);
        Eigen::MatrixXd J;
        for (auto _ : state)
        {
            m.file.formulation->system().denseJacobian(m.q, J);
            benchmark::DoNotOptimize(J.data());
        }
    }

    void evaluateL(benchmark::State &state, const std::string &name)
    {
        const Model &m = model(name);
        Eigen::MatrixXd L;
        for (auto _ : state)
        {
            m.file.formulation->velocity().evaluate(m.q, L);
            benchmark::DoNotOptimize(L.data());
        }
    }

    void analyseVelocity(benchmark::State &state, const std::string &name)
    {
        const Model &m = model(name);
        for (auto _ : state)
            benchmark::DoNotOptimize(mechanisms::analyseVelocity(*m.file.formulation, m.q).detLy);
    }

    void forwardKinematics(benchmark::State &state, const std::string &name)
    {
        const Model &m = model(name);
        const auto &f = *m.file.formulation;
        std::map<std::string, double> inputs;
        for (const auto &n : f.inputNames())
            inputs[n] = f.coordinateValue(f.coordinateIndex(n), m.q) + 0.01;
        for (auto _ : state)
            benchmark::DoNotOptimize(mechanisms::solveConfiguration(f, inputs, f.coordinateValues(m.q, false)).residual);
    }
}

BENCHMARK_CAPTURE(evaluatePhi, three_rrr, std::string("three-rrr"));
BENCHMARK_CAPTURE(evaluatePhi, gough_stewart, std::string("gough-stewart"));
BENCHMARK_CAPTURE(evaluateJacobian, three_rrr, std::string("three-rrr"));
BENCHMARK_CAPTURE(evaluateJacobian, gough_stewart, std::string("gough-stewart"));
BENCHMARK_CAPTURE(evaluateL, three_rrr, std::string("three-rrr"));
BENCHMARK_CAPTURE(evaluateL, gough_stewart_joints, std::string("gough-stewart-joints"));
BENCHMARK_CAPTURE(analyseVelocity, three_rrr, std::string("three-rrr"));
BENCHMARK_CAPTURE(analyseVelocity, gough_stewart_joints, std::string("gough-stewart-joints"));
BENCHMARK_CAPTURE(forwardKinematics, three_rrr, std::string("three-rrr"));
BENCHMARK_CAPTURE(forwardKinematics, gough_stewart, std::string("gough-stewart"));
BENCHMARK_MAIN();
