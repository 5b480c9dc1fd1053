#include "PlanCommand.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <queue>
#include <sstream>

#include <unistd.h>

#include <Eigen/LU>
#include <boost/program_options.hpp>
#include <ompl/base/spaces/constraint/AtlasStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "CommandLine.h"
#include "Commands.h"
#include "HexapodPlanCommand.h"
#include "InterruptWatcher.h"
#include "OutputFile.h"
#include "PlanPlot.h"
#include "singularis/benchmarking/Experiment.h"
#include "singularis/mechanisms/HexapodFile.h"
#include "singularis/mechanisms/InputError.h"
#include "singularis/mechanisms/Kinematics.h"
#include "singularis/planners/AtlasPlanner.h"
#include "singularis/plugins/PluginRegistry.h"
#include "singularis/plugins/ValidityCheckers.h"
#include "singularis/state_spaces/CSpaceConstraint.h"
#include "singularis/state_spaces/VelocityDeterminant.h"

namespace po = boost::program_options;

namespace singularis::apps
{
    namespace
    {
        /** The two plotted named coordinates: `plot`, else two outputs, else the first two inputs,
            else the first two coordinates. */
        std::vector<int> plotCoordinates(const planners::PlanningProblem &problem)
        {
            const mechanisms::Formulation &f = *problem.file.formulation;
            std::vector<std::string> names = problem.plot;
            if (names.empty())
                names = f.outputNames().size() >= 2 ? f.outputNames() : f.inputNames();
            std::vector<int> indices;
            for (const auto &n : names)
                if (indices.size() < 2)
                    indices.push_back(f.coordinateIndex(n));
            for (int i = 0; indices.size() < 2 && i < static_cast<int>(f.coordinates().size()); ++i)
                if (std::find(indices.begin(), indices.end(), i) == indices.end())
                    indices.push_back(i);
            return indices;
        }

        /** Newton on Φ, `fixed` and two plotted coordinates set to (u, v): the configuration at a
            point of the plot plane, near `q`. Only for Value and Angle coordinates. */
        class PlotInverse
        {
        public:
            PlotInverse(const planners::PlanningProblem &problem, const std::vector<int> &plot)
              : formulation_(*problem.file.formulation)
              , equations_(problem.file.formulation, planners::fixedEquations(problem),
                           problem.avoid.value_or(problem.file.formulation->hasInputs() ? state_spaces::Avoid::Forward
                                                                                        : state_spaces::Avoid::Inverse),
                           false)
              , plot_(plot)
            {
                const int nq = equations_.configurationDimension();
                usable_ = equations_.configurationEquations() + 2 == nq;
                for (int k = 0; k < 2 && usable_; ++k)
                {
                    const auto &c = formulation_.coordinates()[plot_[k]];
                    usable_ = c.type != mechanisms::NamedCoordinate::Type::Orientation;
                    Row row;
                    row.angle = c.type == mechanisms::NamedCoordinate::Type::Angle;
                    row.value = row.angle ? c.sine : c.value;
                    row.other = row.angle ? c.cosine : solver::Expression();
                    for (int v = 0; v < nq; ++v)
                    {
                        row.dValue.push_back(row.value.derivative(v));
                        row.dOther.push_back(row.other.derivative(v));
                    }
                    rows_.push_back(std::move(row));
                }
            }

            bool usable() const
            {
                return usable_;
            }

            /** Solves in place; false when Newton does not converge. */
            bool solve(double u, double v, Eigen::VectorXd &q) const
            {
                const int nq = equations_.configurationDimension(), ne = equations_.configurationEquations();
                Eigen::VectorXd f(nq);
                Eigen::MatrixXd J(nq, nq);
                const double target[2] = {u, v};
                for (int iteration = 0; iteration < 25; ++iteration)
                {
                    equations_.function(q, f.head(ne));
                    J.setZero();
                    equations_.jacobian(q, J.topRows(ne));
                    for (int k = 0; k < 2; ++k)
                    {
                        const Row &r = rows_[k];
                        // Value: c(q) − t; angle: sin(θ − t) = s cos t − c sin t.
                        const double a = r.angle ? std::cos(target[k]) : 1.0, b = r.angle ? std::sin(target[k]) : 0.0;
                        f[ne + k] = a * r.value.evaluate(q.data()) - b * r.other.evaluate(q.data()) - (r.angle ? 0.0 : target[k]);
                        for (int c = 0; c < nq; ++c)
                            J(ne + k, c) = a * r.dValue[c].evaluate(q.data()) - b * r.dOther[c].evaluate(q.data());
                    }
                    if (!f.allFinite())
                        return false;
                    if (f.lpNorm<Eigen::Infinity>() < 1e-10)
                        return true;
                    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(J);
                    const Eigen::VectorXd step = lu.solve(f);
                    if (!step.allFinite())
                        return false;
                    for (int c = 0; c < nq; ++c)  // stay near the seed: no step over a quarter of a range
                        if (std::abs(step[c]) > 0.25 * formulation_.system().variable(c).range.width())
                            return false;
                    q -= step;
                }
                return false;
            }

            double determinant(const Eigen::VectorXd &q) const
            {
                return equations_.determinant(q);
            }

        private:
            struct Row
            {
                bool angle = false;
                solver::Expression value;  ///< the value, or the sine of an angle
                solver::Expression other;  ///< the cosine of an angle
                std::vector<solver::Expression> dValue, dOther;
            };
            const mechanisms::Formulation &formulation_;
            state_spaces::CSpaceConstraint equations_;
            std::vector<int> plot_;
            std::vector<Row> rows_;
            bool usable_ = false;
        };
    }

    nlohmann::json planJson(const planners::PlanningProblem &problem, const planners::PlanningContext &context,
                            const PlanReport &report)
    {
        const mechanisms::Formulation &f = *problem.file.formulation;
        const state_spaces::MechanismConstraint &c = *context.constraint;
        const int nq = c.configurationDimension();
        nlohmann::json out;
        out["status"] = report.status;
        out["planner"] = report.planner;
        out["mechanism"] = problem.file.name;
        out["states"] = nlohmann::json::array();
        out["det_Ly"] = nlohmann::json::array();
        if (f.hasOutputs())
            out["det_Lz"] = nlohmann::json::array();
        // det L_y and det L_z by LU (VelocityDeterminant), where the blocks are square.
        const mechanisms::VelocityEquation &L = f.velocity();
        std::optional<state_spaces::VelocityDeterminant> detLy, detLz;
        if (f.hasInputs() && static_cast<int>(L.yColumns().size()) == L.rows)
            detLy.emplace(L, L.yColumns(), nq);
        if (f.hasOutputs() && static_cast<int>(L.zColumns().size()) == L.rows)
            detLz.emplace(L, L.zColumns(), nq);
        double residual = 0.0, length = 0.0;
        int signChanges = 0, signChangesLz = 0;
        double previousDet = 0.0, previousDetLz = 0.0;
        for (std::size_t k = 0; k < report.states.size(); ++k)
        {
            const Eigen::VectorXd &x = report.states[k];
            const Eigen::VectorXd q = c.configuration(x);
            nlohmann::json state = nlohmann::json::object();
            for (const bool outputs : {false, true})
                for (const auto &[name, value] : f.coordinateValues(q, outputs))
                    state[name] = jsonNumber(value);
            if (problem.avoid)
                state["b"] = jsonNumber(x[c.coordinateDimension()]);
            out["states"].push_back(state);
            const double dy = detLy ? detLy->value(q) : std::nan("");
            out["det_Ly"].push_back(jsonNumber(dy));
            const double dz = detLz ? detLz->value(q) : std::nan("");
            if (f.hasOutputs())
                out["det_Lz"].push_back(detLz ? jsonNumber(dz) : nlohmann::json(nullptr));
            if (k > 0 && dy * previousDet < 0.0)
                ++signChanges;
            if (k > 0 && dz * previousDetLz < 0.0)
                ++signChangesLz;
            previousDet = dy;
            previousDetLz = dz;
            residual = std::max(residual, c.residual(x));
            if (k > 0)
                length += (x - report.states[k - 1]).norm();
        }
        out["residual_max"] = report.states.empty() ? nlohmann::json(nullptr) : jsonNumber(residual);
        out["length"] = report.states.empty() ? nlohmann::json(nullptr) : jsonNumber(length);
        // No states (timeout, no_path): no sign was seen to change or not.
        const auto count = [&report](int n) { return report.states.empty() ? nlohmann::json(nullptr) : nlohmann::json(n); };
        out["det_Ly_sign_changes"] = count(signChanges);
        if (detLz)
            out["det_Lz_sign_changes"] = count(signChangesLz);
        out["charts"] = report.charts;
        out["time_s"] = report.seconds;
        out["search_time_s"] = report.searchSeconds ? jsonNumber(*report.searchSeconds) : nlohmann::json(nullptr);
        out["solve_time_s"] = report.solveSeconds ? jsonNumber(*report.solveSeconds) : nlohmann::json(nullptr);
        out["interrupted"] = report.interrupted;
        out["stopped_by"] = report.stoppedBy.empty() ? nlohmann::json(nullptr) : nlohmann::json(report.stoppedBy);
        out["failure"] = report.failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(report.failure);
        return out;
    }

    std::string planSvg(const planners::PlanningProblem &problem, const planners::PlanningContext &context,
                        const PlanReport &report, const planners::Atlas *atlas,
                        const std::vector<ProjectedBox> &singularityBoxes)
    {
        const mechanisms::Formulation &f = *problem.file.formulation;
        const state_spaces::MechanismConstraint &c = *context.constraint;
        const std::vector<int> plot = plotCoordinates(problem);
        auto project = [&](const Eigen::VectorXd &x) {
            const Eigen::VectorXd q = c.configuration(x);
            return Eigen::Vector2d(f.coordinateValue(plot[0], q), f.coordinateValue(plot[1], q));
        };
        PlanPlot picture;
        std::ostringstream title;
        title << problem.file.name << ": " << report.planner << ", " << report.status << ", " << report.charts << " charts";
        picture.title = title.str();
        picture.xName = f.coordinates()[plot[0]].name;
        picture.yName = f.coordinates()[plot[1]].name;
        picture.xPeriodic = f.coordinates()[plot[0]].type != mechanisms::NamedCoordinate::Type::Value;
        picture.yPeriodic = f.coordinates()[plot[1]].type != mechanisms::NamedCoordinate::Type::Value;
        if (atlas)
            addAtlas(picture, *atlas, project);
        for (const auto &x : report.states)
            picture.path.push_back(project(x));
        picture.start = project(context.start);
        picture.goal = project(context.goal);
        picture.boxes = singularityBoxes;
        const PlotPlane plane = plotPlane(picture);
        const Eigen::Vector2d lo(plane.x0, plane.y0), hi(plane.x1, plane.y1), start = picture.start;

        // The watched singularity locus, unless given as boxes: sign changes of det on a grid of
        // the plot plane, each cell solved by Newton from a solved neighbour (flood fill from the
        // start), so it stays on the start's branch (e.g. its working mode).
        std::ostringstream overlay;
        const PlotInverse inverse(problem, plot);
        if (singularityBoxes.empty() && inverse.usable())
        {
            constexpr int N = 72;
            std::vector<double> det(N * N, std::nan(""));
            std::vector<bool> seen(N * N, false);
            std::vector<Eigen::VectorXd> solved(N * N);
            auto cell = [&](double value, double a, double b) {
                return std::clamp(static_cast<int>((value - a) / (b - a) * N), 0, N - 1);
            };
            std::queue<std::pair<int, Eigen::VectorXd>> open;
            const int first = cell(start[1], lo[1], hi[1]) * N + cell(start[0], lo[0], hi[0]);
            open.emplace(first, problem.startConfiguration);
            seen[first] = true;
            while (!open.empty())
            {
                auto [k, q] = open.front();
                open.pop();
                const int i = k % N, j = k / N;
                if (!inverse.solve(lo[0] + (i + 0.5) * (hi[0] - lo[0]) / N, lo[1] + (j + 0.5) * (hi[1] - lo[1]) / N, q))
                    continue;
                det[k] = inverse.determinant(q);
                solved[k] = q;
                for (const auto &[di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}})
                {
                    const int ni = i + di, nj = j + dj;
                    if (ni < 0 || nj < 0 || ni >= N || nj >= N || seen[nj * N + ni])
                        continue;
                    seen[nj * N + ni] = true;
                    open.emplace(nj * N + ni, q);
                }
            }
            // A sign change between neighbours on one branch. The flood fill may have crossed a
            // fold of the plot projection (e.g. a leg changing working mode), where neighbouring
            // cells hold distant configurations: skip pairs 5 times farther apart than usual.
            std::vector<double> steps;
            for (int k = 0; k + 1 < N * N; ++k)
                if (!std::isnan(det[k]) && !std::isnan(det[k + 1]) && (k + 1) % N != 0)
                    steps.push_back((solved[k] - solved[k + 1]).norm());
            std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
            const double jump = steps.empty() ? 0.0 : 5.0 * steps[steps.size() / 2];
            overlay << "<g fill=\"#d62728\">\n";
            for (int j = 0; j < N; ++j)
                for (int i = 0; i < N; ++i)
                    for (const auto &[di, dj] : {std::pair{1, 0}, std::pair{0, 1}})
                    {
                        if (i + di >= N || j + dj >= N)
                            continue;
                        const int ka = j * N + i, kb = (j + dj) * N + i + di;
                        if (det[ka] * det[kb] < 0.0 && (solved[ka] - solved[kb]).norm() < jump)
                            overlay << "<circle cx=\"" << plane.px(lo[0] + (i + 0.5 + 0.5 * di) * (hi[0] - lo[0]) / N)
                                << "\" cy=\"" << plane.py(lo[1] + (j + 0.5 + 0.5 * dj) * (hi[1] - lo[1]) / N)
                                << "\" r=\"2\"/>\n";
                    }
            overlay << "</g>\n";
        }

        return planPlotSvg(picture, plane, overlay.str());
    }

    const planners::Atlas *PlanRun::atlas() const
    {
        const auto *atlasPlanner = dynamic_cast<const planners::AtlasPlanner *>(planner.get());
        return atlasPlanner ? atlasPlanner->atlas() : nullptr;
    }

    std::string registeredPlannerName(const std::string &name)
    {
        const std::string bare = name.rfind("ompl:", 0) == 0 ? name.substr(5) : name;
        const std::string registered = plugins::builtinPlugins().planners().match(bare);  // any letter case
        return registered.empty() ? bare : registered;
    }

    std::string unknownPlannerMessage(const std::string &name)
    {
        const plugins::PluginRegistry registry = plugins::builtinPlugins();
        if (registry.planners().has(registeredPlannerName(name)))
            return {};
        std::string known;
        for (const auto &n : registry.planners().names())
            known += (known.empty() ? "" : ", ") + (benchmarking::ownsItsAtlas(n) ? n : "ompl:" + n);
        return "unknown planner '" + name + "' (known: " + known + ")";
    }

    std::size_t chartCount(const ompl::base::Planner &planner, const ompl::geometric::SimpleSetup &setup)
    {
        if (const auto *atlasPlanner = dynamic_cast<const planners::AtlasPlanner *>(&planner); atlasPlanner && atlasPlanner->atlas())
            return atlasPlanner->atlas()->chartCount();
        if (const auto *space = dynamic_cast<const ompl::base::AtlasStateSpace *>(setup.getStateSpace().get()))
            return space->getChartCount();
        return 0;
    }

    std::string planStatus(ompl::base::PlannerStatus status, const ompl::base::Planner &planner)
    {
        using Status = ompl::base::PlannerStatus;
        const auto *atlasPlanner = dynamic_cast<const planners::AtlasPlanner *>(&planner);
        if (status == Status::EXACT_SOLUTION)
            return "solved";
        if (atlasPlanner && atlasPlanner->noPathProved())
            return "no_path";
        if (status == Status::TIMEOUT || status == Status::APPROXIMATE_SOLUTION)
            return "timeout";
        return "failed";
    }

    std::string planFailure(ompl::base::PlannerStatus status, const ompl::base::Planner &planner)
    {
        using Status = ompl::base::PlannerStatus;
        if (planStatus(status, planner) != "failed")
            return {};
        switch (static_cast<Status::StatusType>(status))
        {
            case Status::INVALID_START:
                return "invalid_start";
            case Status::INVALID_GOAL:
                return "invalid_goal";
            case Status::UNRECOGNIZED_GOAL_TYPE:
                return "unrecognized_goal_type";
            case Status::ABORT:
                return "aborted";
            case Status::CRASH:
                return "crash";
            default:
                return "unknown";
        }
    }

    nlohmann::json failedExpansionsJson(const planners::Atlas *atlas, const std::string &status)
    {
        if (atlas == nullptr)
            return nullptr;
        const std::size_t failed = atlas->failedExpansionCount();
        if (status == "no_path" && failed > 0)
            std::cerr << "plan: note: the atlas closed with " << failed
                      << " vertices where no chart could be made (the projection, or the tests (5.10) and (5.11), "
                         "failed down to r/2^k): a path may pass there at another r, epsilon or alpha\n";
        return failed;
    }

    std::string planSummary(const std::string &status, const std::string &failure, double seconds,
                            std::size_t charts, const std::string &stoppedBy)
    {
        std::ostringstream line;
        line << "plan: " << status;
        if (!failure.empty())
            line << " (" << failure << ")";
        line << " in " << seconds << " s, " << charts << " charts";
        if (!stoppedBy.empty())
            line << " (stopped by " << stoppedBy << ")";
        return line.str();
    }

    int planExitCode(const std::string &status, bool interrupted)
    {
        return interrupted ? 130 : status == "timeout" || status == "failed" ? 1 : 0;
    }

    std::string stopCause(const ompl::base::Planner &planner, const std::string &status, bool interrupted)
    {
        if (interrupted)
            return "interrupt";
        if (status != "timeout")
            return {};
        const auto *atlasPlanner = dynamic_cast<const planners::AtlasPlanner *>(&planner);
        const std::string limit = atlasPlanner ? atlasPlanner->limitReached() : std::string();
        return limit.empty() ? "time_limit" : limit;
    }

    void showProgress(ompl::base::Planner &planner)
    {
        if (auto *atlasPlanner = dynamic_cast<planners::AtlasPlanner *>(&planner))
            atlasPlanner->setProgressCallback([atlasPlanner, last = -1.0](std::size_t charts, double seconds) mutable {
                if (last >= 0.0 && seconds - last < 0.5)  // fast small atlases: at most two lines a second
                    return;
                last = seconds;
                const planners::Atlas *atlas = atlasPlanner->atlas();
                std::cerr << "plan: " << charts << " charts, " << seconds << " s, "
                          << std::lround(atlas ? static_cast<double>(atlas->memoryBytes()) / planners::AtlasPlanner::kMegabyte : 0.0)
                          << " MB\n";
            });
    }

    void checkFilePlanner(const std::string &file, const planners::PlannerSettings &settings)
    {
        const std::string message = unknownPlannerMessage(settings.planner);
        if (!message.empty())
            throw mechanisms::InputError(file, settings.plannerLine, settings.plannerColumn, message);
    }

    PlanRun preparePlanner(const planners::PlanningProblem &problem, const std::string &plannerName)
    {
        const std::string registered = registeredPlannerName(plannerName);
        const plugins::PluginRegistry registry = plugins::builtinPlugins();
        if (const std::string message = unknownPlannerMessage(plannerName); !message.empty())
            throw UsageError{message};
        const bool ours = benchmarking::ownsItsAtlas(registered);

        PlanRun run;
        run.context = registry.spaces().get(ours ? "projected" : problem.space)(problem);
        plugins::installValidityCheckers(run.context, problem, registry);
        run.planner = registry.planners().get(registered)(run.context.setup->getSpaceInformation());
        planners::configurePlanner(*run.planner, problem, run.context);
        return run;
    }

    PlanRun runPlanner(const planners::PlanningProblem &problem, const std::string &plannerName, double timeLimit,
                       const std::atomic<bool> *interrupt)
    {
        PlanRun run = preparePlanner(problem, plannerName);
        const planners::PlanningContext &context = run.context;
        showProgress(*run.planner);
        const auto *atlasPlanner = dynamic_cast<const planners::AtlasPlanner *>(run.planner.get());
        context.setup->setPlanner(run.planner);
        context.setup->setup();
        std::cerr << "plan: " << problem.file.name << " with " << plannerName << " (manifold dimension "
                  << context.constraint->getManifoldDimension() << " in R^" << context.constraint->getAmbientDimension()
                  << "), time limit " << timeLimit << " s\n";

        PlanReport &report = run.report;
        report.planner = plannerName;
        const bool ours = benchmarking::ownsItsAtlas(registeredPlannerName(plannerName));
        if (!ours && problem.clearancePenalty)
            std::cerr << "plan: note: 'collision_penalty' weights the costs of the atlas planners only; " << plannerName
                      << " plans without it\n";
        if (ours && problem.file.root["planning"]["space"])
            std::cerr << "plan: note: 'space' is for OMPL's planners; " << plannerName << " plans on its own atlas\n";
        // Each component of M keeps the sign of the watched determinant (Sect. 5.2): a goal of the
        // other sign is in another component. The planner still runs (an atlas planner proves it by
        // closing its atlas, OMPL's run to their limit), but the reason is told first.
        const bool otherComponent =
            context.branch != 0 &&
            context.constraint->determinant(context.constraint->configuration(context.goal)) * context.branch < 0;
        if (otherComponent)
            std::cerr << "plan: note: the start and the goal have opposite signs of the watched determinant: every path "
                         "between them crosses the singularity locus, so none avoids it (Sect. 5.2)\n";
        // A start or goal that the validity checkers reject (a collision, a box set) fails at once,
        // whatever the planner (OMPL's would run to their limit on an invalid goal).
        for (const auto &[x, what, failure] : {std::make_tuple(&context.start, "start", "invalid_start"),
                                               std::make_tuple(&context.goal, "goal", "invalid_goal")})
        {
            if (otherComponent && std::string(what) == "goal")
                continue;  // the atlas closes without it: no_path
            if (!context.isValid(*x))
            {
                std::cerr << "plan: the " << what << " is not valid: a collision, a box set of the file's 'validity', or "
                          << "outside the domain (`singularis validity` tells which)\n";
                report.status = "failed";
                report.failure = failure;
                return run;
            }
        }
        ompl::base::PlannerTerminationCondition ptc = planners::timeLimitCondition(timeLimit);
        if (interrupt)
            ptc = ompl::base::plannerOrTerminationCondition(
                ptc, ompl::base::PlannerTerminationCondition([interrupt] { return interrupt->load(); }));
        const ompl::base::PlannerStatus status = planners::solveUntil(*context.setup, *context.constraint, ptc);
        report.seconds = context.setup->getLastPlanComputationTime();
        if (atlasPlanner)
        {
            report.searchSeconds = atlasPlanner->searchSeconds();
            report.solveSeconds = atlasPlanner->solveSeconds();
        }
        report.charts = chartCount(*run.planner, *context.setup);
        report.status = planStatus(status, *run.planner);
        report.failure = planFailure(status, *run.planner);
        if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
        {
            ompl::geometric::PathGeometric path = context.setup->getSolutionPath();
            if (!ours)
                path.interpolate();  // OMPL: the dense geodesic, states about delta apart
            // OMPL's planners check their motions, and some (PRM, the KPIECEs on the projected
            // space) return paths whose dense geodesic leaves the valid set (an obstacle): every
            // state is checked, and such a path is not a solution.
            const ompl::base::SpaceInformationPtr &si = context.setup->getSpaceInformation();
            std::size_t invalid = 0, first = 0;
            for (std::size_t k = 0; k < path.getStateCount(); ++k)
                if (!si->isValid(path.getState(k)) && invalid++ == 0)
                    first = k;
            if (invalid > 0)
            {
                std::cerr << "plan: " << plannerName << " returned a path with " << invalid << " of " << path.getStateCount()
                          << " states invalid (the first: state " << first
                          << "; a collision, or outside the domain): it is not reported as solved\n";
                report.status = "failed";
                report.failure = "invalid_path";
            }
            else
                for (const ompl::base::State *st : path.getStates())
                    report.states.emplace_back(*st->as<ompl::base::ConstrainedStateSpace::StateType>());
        }
        // Ctrl-C also ends an optimising planner (PRMstar) that had a path: it is then solved, and
        // interrupted all the same.
        report.interrupted = interrupt && interrupt->load();
        report.stoppedBy = stopCause(*run.planner, report.status, report.interrupted);
        return run;
    }

    int planCommand(const std::vector<std::string> &args)
    {
        const char *usage = "usage: singularis plan PROBLEM.yaml [--planner atlas_astar|atlas_gbf|ompl:NAME] "
                            "[--time-limit T] [--seed S] --out path.json [--svg FILE]";
        po::options_description options("singularis plan");
        options.add_options()("file", po::value<std::string>()->required(), "problem file")(
            "planner", po::value<std::string>(), "planner (default: the file's, else atlas_astar)")(
            "time-limit", po::value<double>(), "seconds (default: the file's, else 10)")(
            "seed", po::value<long long>()->default_value(1), "seed of OMPL's random numbers")(
            "out", po::value<std::string>()->required(), "path.json")("svg", po::value<std::string>(), "plot");
        const po::variables_map vm = parseCommandLine(args, options, "file", usage);
        if (vm.count("time-limit") && !(vm["time-limit"].as<double>() > 0.0))
            throw UsageError{std::string("--time-limit must be positive\n") + usage};

        std::vector<std::string> targets{vm["out"].as<std::string>()};  // checked before planning, not after
        if (vm.count("svg"))
            targets.push_back(vm["svg"].as<std::string>());
        checkOutputs(targets, {vm["file"].as<std::string>()});
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(positiveInteger(vm, "seed", usage));  // before any planner draws a number
        if (mechanisms::isHexapodFile(vm["file"].as<std::string>()))
        {
            try
            {
                return planHexapod(vm["file"].as<std::string>(),
                                   vm.count("planner") ? std::optional(vm["planner"].as<std::string>()) : std::nullopt,
                                   vm.count("time-limit") ? std::optional(vm["time-limit"].as<double>()) : std::nullopt,
                                   vm["out"].as<std::string>(),
                                   vm.count("svg") ? std::optional(vm["svg"].as<std::string>()) : std::nullopt);
            }
            catch (const UsageError &e)
            {
                throw UsageError{e.message + "\n" + usage};
            }
        }
        const planners::PlanningProblem problem = planners::loadPlanningProblem(vm["file"].as<std::string>());
        if (!vm.count("planner"))
            checkFilePlanner(vm["file"].as<std::string>(), problem);
        const std::string plannerName = vm.count("planner") ? vm["planner"].as<std::string>() : problem.planner;
        const double timeLimit = vm.count("time-limit") ? vm["time-limit"].as<double>() : problem.timeLimit;
        PlanRun run;
        try
        {
            const InterruptWatcher watcher;
            run = runPlanner(problem, plannerName, timeLimit, &watcher.flag());
        }
        catch (const UsageError &e)
        {
            throw UsageError{e.message + "\n" + usage};
        }
        const PlanReport &report = run.report;
        const planners::PlanningContext &context = run.context;

        nlohmann::json json = planJson(problem, context, report);
        json["failed_expansions"] = failedExpansionsJson(run.atlas(), report.status);
        std::vector<std::pair<std::string, std::string>> outputs{{vm["out"].as<std::string>(), json.dump(2) + "\n"}};
        if (vm.count("svg"))
            outputs.emplace_back(vm["svg"].as<std::string>(), planSvg(problem, context, report, run.atlas()));
        writeAllAtomically(outputs);
        std::cerr << planSummary(report.status, report.failure, report.seconds, report.charts, report.stoppedBy);
        if (!report.states.empty())
            std::cerr << ", " << report.states.size() << " states, length " << json["length"].get<double>();
        std::cerr << "\n";
        return planExitCode(report.status, report.interrupted);
    }
}
