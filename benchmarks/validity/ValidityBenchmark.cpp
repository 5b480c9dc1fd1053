// Validity-check throughput on the 3-RRR (issue 7): FCL collision and distance queries of
// three-rrr-obstacle.yaml, and the R-tree box-set checker over the complete forward singularity set
// of the constant-orientation slice saved in three-rrr-plan-forward.boxes.json (2209 boxes, sigma
// 0.25, margin 0.001 as in three-rrr-singularity-boxes.yaml), at configurations along the straight
// start-goal segment projected onto C; and the same checker over 20000 boxes of side 0.1 centred
// near those configurations (a set as large as a fine singularity set), to see how the R-tree
// scales. Counters: items_per_second = checks/s.
#include <random>

#include <benchmark/benchmark.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "singularis/mechanisms/Geometry.h"
#include "singularis/planners/PlanningProblem.h"
#include "singularis/state_spaces/BoxSetFile.h"
#include "singularis/state_spaces/BoxSetValidityChecker.h"
#include "singularis/state_spaces/CollisionModel.h"
#include "singularis/state_spaces/CSpaceConstraint.h"

using namespace singularis;

namespace
{
    struct Scene
    {
        planners::PlanningProblem problem = planners::loadPlanningProblem(std::string(SINGULARIS_MODELS_DIR) + "/three-rrr-obstacle.yaml");
        std::vector<Eigen::VectorXd> configurations;
        std::unique_ptr<state_spaces::CollisionModel> collisions;
        std::unique_ptr<state_spaces::BoxSetValidityChecker> boxes;
        std::unique_ptr<state_spaces::BoxSetValidityChecker> manyBoxes;

        Scene()
        {
            const state_spaces::CSpaceConstraint cspace(problem.file.formulation, planners::fixedEquations(problem),
                                                        state_spaces::Avoid::Forward);
            for (int i = 0; i <= 500; ++i)
            {
                Eigen::VectorXd q = problem.startConfiguration + (problem.goalConfiguration - problem.startConfiguration) * (i / 500.0);
                if (cspace.project(q))
                    configurations.push_back(q);
            }
            collisions = std::make_unique<state_spaces::CollisionModel>(
                std::dynamic_pointer_cast<const mechanisms::JointFormulation>(problem.file.formulation),
                mechanisms::loadGeometry(problem.file));
            const state_spaces::BoxSetFile set =
                state_spaces::readBoxSetFile(std::string(SINGULARIS_MODELS_DIR) + "/three-rrr-plan-forward.boxes.json");
            const int nq = static_cast<int>(problem.startConfiguration.size());
            const auto si = std::make_shared<ompl::base::SpaceInformation>(std::make_shared<ompl::base::RealVectorStateSpace>(nq));
            boxes = std::make_unique<state_spaces::BoxSetValidityChecker>(si, set.boxes, nq, 0.001,
                                                                          state_spaces::BoxSetValidityChecker::Mode::Avoid);
            std::mt19937 rng(1);
            std::normal_distribution<double> offset(0.0, 0.2);
            solver::BoxSet many;
            for (int k = 0; k < 20000; ++k)
            {
                const Eigen::VectorXd &q = configurations[k % configurations.size()];
                solver::SolutionBox b;
                for (int i = 0; i < nq; ++i)
                {
                    const double c = q[i] + offset(rng);
                    b.box.push_back({c - 0.05, c + 0.05});
                }
                many.boxes.push_back(b);
            }
            manyBoxes = std::make_unique<state_spaces::BoxSetValidityChecker>(si, many, nq, 0.0,
                                                                              state_spaces::BoxSetValidityChecker::Mode::Avoid);
        }
    };

    const Scene &scene()
    {
        static const Scene s;
        return s;
    }

    template <typename Check>
    void run(benchmark::State &state, Check check)
    {
        const auto &qs = scene().configurations;
        std::size_t k = 0;
        long invalid = 0;
        for (auto _ : state)
        {
            invalid += check(qs[k]) ? 0 : 1;
            k = (k + 1) % qs.size();
        }
        state.SetItemsProcessed(state.iterations());
        state.counters["invalid_fraction"] = static_cast<double>(invalid) / static_cast<double>(state.iterations());
    }
}

static void BM_FclCollision(benchmark::State &state)
{
    run(state, [](const Eigen::VectorXd &q) { return !scene().collisions->inCollision(q); });
}
BENCHMARK(BM_FclCollision);

static void BM_FclDistance(benchmark::State &state)
{
    run(state, [](const Eigen::VectorXd &q) { return scene().collisions->minDistance(q) > 0.0; });
}
BENCHMARK(BM_FclDistance);

static void BM_SingularityBoxes(benchmark::State &state)
{
    state.counters["boxes"] = static_cast<double>(scene().boxes->boxCount());
    run(state, [](const Eigen::VectorXd &q) { return scene().boxes->isValid(q); });
}
BENCHMARK(BM_SingularityBoxes);

static void BM_TwentyThousandBoxes(benchmark::State &state)
{
    run(state, [](const Eigen::VectorXd &q) { return scene().manyBoxes->isValid(q); });
}
BENCHMARK(BM_TwentyThousandBoxes);

BENCHMARK_MAIN();
