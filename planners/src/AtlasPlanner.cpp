#include "singularis/planners/AtlasPlanner.h"

#include <limits>
#include <queue>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/constraint/ConstrainedStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Time.h>

#include "singularis/state_spaces/SingularityFreeConstraint.h"

namespace singularis::planners
{
    namespace
    {
        using StateType = ompl::base::ConstrainedStateSpace::StateType;

        Eigen::VectorXd toVector(const ompl::base::State *state)
        {
            return *state->as<StateType>();
        }

        /** Eq. (5.15). */
        double euclidean(const Eigen::VectorXd &a, const Eigen::VectorXd &b)
        {
            return (a - b).norm();
        }
    }

    AtlasPlanner::AtlasPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name, bool greedy)
      : ompl::base::Planner(si, name), greedy_(greedy), cost_(&euclidean)
    {
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = false;
        specs_.multithreaded = false;
        declareParam<double>("r", this, &AtlasPlanner::setRadius, &AtlasPlanner::getRadius, "0.001:0.01:10.");
        declareParam<double>("epsilon", this, &AtlasPlanner::setEpsilon, &AtlasPlanner::getEpsilon, "0.001:0.01:10.");
        declareParam<double>("alpha", this, &AtlasPlanner::setAlpha, &AtlasPlanner::getAlpha, "0.01:0.01:1.57");
        declareParam<double>("b_max", this, &AtlasPlanner::setBMax, &AtlasPlanner::getBMax, "0.:1.:1000.");
        declareParam<unsigned>("max_charts", this, &AtlasPlanner::setMaxCharts, &AtlasPlanner::getMaxCharts,
                               "1:1000:10000000");
        declareParam<double>("delta", this, &AtlasPlanner::setDelta, &AtlasPlanner::getDelta, "0.001:0.01:1.");
        declareParam<bool>("full_atlas", this, &AtlasPlanner::setFullAtlas, &AtlasPlanner::getFullAtlas, "0,1");
        addPlannerProgressProperty("charts INTEGER", [this] { return std::to_string(progressCharts_.load()); });
    }

    AtlasPlanner::~AtlasPlanner()
    {
        freeDataStates();
    }

    void AtlasPlanner::setRadius(double r)
    {
        if (!(r > 0.0))
            throw ompl::Exception(getName(), "r must be positive");
        parameters_.radius = r;
        atlas_.reset();
    }

    void AtlasPlanner::setEpsilon(double epsilon)
    {
        if (!(epsilon > 0.0))
            throw ompl::Exception(getName(), "epsilon must be positive");
        parameters_.epsilon = epsilon;
        atlas_.reset();
    }

    void AtlasPlanner::setAlpha(double alpha)
    {
        if (!(alpha > 0.0 && alpha < M_PI / 2.0))
            throw ompl::Exception(getName(), "alpha must be in (0, pi/2)");
        parameters_.alpha = alpha;
        atlas_.reset();
    }

    void AtlasPlanner::setBMax(double bMax)
    {
        if (!(bMax >= 0.0))
            throw ompl::Exception(getName(), "b_max must be positive (or 0: the ambient bounds)");
        bMax_ = bMax;
        atlas_.reset();
        setup_ = false;
    }

    void AtlasPlanner::setMaxCharts(unsigned maxCharts)
    {
        if (maxCharts < 2)
            throw ompl::Exception(getName(), "max_charts must be at least 2");
        parameters_.maxCharts = maxCharts;
        atlas_.reset();
    }

    void AtlasPlanner::setDelta(double delta)
    {
        if (!(delta > 0.0))
            throw ompl::Exception(getName(), "delta must be positive");
        delta_ = delta;
    }

    void AtlasPlanner::setFullAtlas(bool full)
    {
        fullAtlas_ = full;
        atlas_.reset();
    }

    void AtlasPlanner::setTransitionCost(TransitionCost cost)
    {
        cost_ = cost ? std::move(cost) : TransitionCost(&euclidean);
    }

    void AtlasPlanner::setHeuristic(Heuristic heuristic)
    {
        heuristic_ = std::move(heuristic);
    }

    double AtlasPlanner::heuristic(const Eigen::VectorXd &x, const Eigen::VectorXd &goal) const
    {
        return heuristic_ ? heuristic_(x, goal) : cost_(x, goal);  // Eq. (5.16)
    }

    void AtlasPlanner::setup()
    {
        ompl::base::Planner::setup();
        const auto space = std::dynamic_pointer_cast<ompl::base::ConstrainedStateSpace>(si_->getStateSpace());
        if (!space)
            throw ompl::Exception(getName(), "needs a ConstrainedStateSpace (e.g. ProjectedStateSpace)");
        const auto ambient = std::dynamic_pointer_cast<ompl::base::RealVectorStateSpace>(space->getSpace());
        if (!ambient)
            throw ompl::Exception(getName(), "needs a RealVectorStateSpace as ambient space");
        constraint_ = space->getConstraint();
        domain_ = ambient->getBounds();
        if (bMax_ > 0.0)
            if (const auto *sf = dynamic_cast<const state_spaces::SingularityFreeConstraint *>(constraint_.get()))
            {
                const auto b = static_cast<std::size_t>(sf->bIndex());
                domain_.low[b] = std::max(domain_.low[b], -bMax_);
                domain_.high[b] = std::min(domain_.high[b], bMax_);
            }
        atlas_.reset();
    }

    void AtlasPlanner::clear()
    {
        ompl::base::Planner::clear();
        atlas_.reset();
        invalidTransitions_.clear();
        chartPath_.clear();
        noPathProved_ = false;
        freeDataStates();
    }

    std::unique_ptr<Atlas> AtlasPlanner::makeAtlas() const
    {
        return std::make_unique<Atlas>(constraint_, domain_, parameters_);
    }

    bool AtlasPlanner::acceptable(const Eigen::VectorXd &x, ompl::base::State *scratch) const
    {
        return constraint_->isSatisfied(x) && validInDomain(x, scratch);
    }

    bool AtlasPlanner::validInDomain(const Eigen::VectorXd &x, ompl::base::State *scratch) const
    {
        if (!atlas_->inDomain(x))
            return false;
        scratch->as<StateType>()->copy(x);
        return si_->isValid(scratch);
    }

    bool AtlasPlanner::refine(int owner, const Eigen::VectorXd &from, const Eigen::VectorXd &to,
                              std::vector<Eigen::VectorXd> &states, const ompl::base::PlannerTerminationCondition &ptc) const
    {
        if ((to - from).norm() < 1e-12)
            return true;
        const std::size_t first = states.size();
        if (!atlas_->refineSegment(owner, from, to, delta_, states, ptc))
            return false;
        // Each refined state passed the projection's own test, ‖F‖ ≤ the constraint's tolerance.
        ompl::base::State *scratch = si_->allocState();
        bool ok = true;
        for (std::size_t i = first; i < states.size() && ok; ++i)
            ok = validInDomain(states[i], scratch);
        si_->freeState(scratch);
        return ok;
    }

    std::vector<int> AtlasPlanner::search(int start, int goal, const Eigen::VectorXd &xGoal, bool expand,
                                          const ompl::base::PlannerTerminationCondition &ptc, bool &stopped)
    {
        enum class Mark : unsigned char
        {
            Unseen,
            Open,
            Closed
        };
        std::vector<double> G, f;
        std::vector<int> parent;
        std::vector<Mark> mark;
        auto grow = [&](std::size_t n) {
            if (G.size() < n)
            {
                G.resize(n, 0.0);
                f.resize(n, 0.0);
                parent.resize(n, -1);
                mark.resize(n, Mark::Unseen);
            }
        };
        using Entry = std::pair<double, int>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;  // H, a binary heap

        const ompl::time::point began = ompl::time::now();
        std::size_t reported = atlas_->chartCount();
        stopped = false;
        grow(atlas_->chartCount());
        f[start] = heuristic(atlas_->chart(start).centre(), xGoal);
        mark[start] = Mark::Open;
        open.emplace(f[start], start);
        while (!open.empty())
        {
            const auto [fi, i] = open.top();  // Algorithm 5.1, line 11: ExtractMin(H)
            open.pop();
            if (mark[i] == Mark::Closed || fi != f[i])
                continue;  // a stale heap entry
            if (i == goal)
            {
                std::vector<int> path;
                for (int c = goal; c >= 0; c = parent[c])
                    path.push_back(c);
                return {path.rbegin(), path.rend()};
            }
            if (expand && !atlas_->chart(i).closed())
            {
                const std::size_t before = atlas_->chartCount();
                if (!atlas_->expand(i, ptc))  // lines 13–20
                {
                    stopped = true;
                    return {};
                }
                grow(atlas_->chartCount());
                progressCharts_ = atlas_->chartCount();
                // A new chart may also neighbour charts closed earlier, whose costs are final:
                // relax it from them too, so that the lazily growing graph is searched as if
                // it had been there from the start.
                for (std::size_t j = before; j < atlas_->chartCount(); ++j)
                    for (int k : atlas_->chart(static_cast<int>(j)).neighbours())
                        if (mark[k] == Mark::Closed && !greedy_ && atlas_->chart(static_cast<int>(j)).inDomain() &&
                            !invalidTransitions_.count({k, static_cast<int>(j)}))
                        {
                            const double g = G[k] + cost_(atlas_->chart(k).centre(), atlas_->chart(static_cast<int>(j)).centre());
                            if (mark[j] == Mark::Unseen || g < G[j])
                            {
                                G[j] = g;
                                parent[j] = k;
                                f[j] = g + heuristic(atlas_->chart(static_cast<int>(j)).centre(), xGoal);
                                mark[j] = Mark::Open;
                                open.emplace(f[j], static_cast<int>(j));
                            }
                        }
                if (progress_ && atlas_->chartCount() >= reported + 1000)
                {
                    reported = atlas_->chartCount();
                    progress_(reported, ompl::time::seconds(ompl::time::now() - began));
                }
            }
            mark[i] = Mark::Closed;  // line 21
            const Eigen::VectorXd &xi = atlas_->chart(i).centre();
            for (int j : atlas_->chart(i).neighbours())  // lines 22–31
            {
                if (mark[j] == Mark::Closed || !atlas_->chart(j).inDomain() || invalidTransitions_.count({i, j}))
                    continue;
                const Eigen::VectorXd &xj = atlas_->chart(j).centre();
                const double g = greedy_ ? 0.0 : G[i] + cost_(xi, xj);
                if (mark[j] == Mark::Unseen || g < G[j])
                {
                    G[j] = g;
                    parent[j] = i;
                    f[j] = g + heuristic(xj, xGoal);
                    mark[j] = Mark::Open;
                    open.emplace(f[j], j);
                }
            }
        }
        return {};
    }

    ompl::base::PlannerStatus AtlasPlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        const ompl::time::point began = ompl::time::now();
        const ompl::base::PlannerStatus status = plan(ptc);
        solveSeconds_ = ompl::time::seconds(ompl::time::now() - began);
        return status;
    }

    ompl::base::PlannerStatus AtlasPlanner::plan(const ompl::base::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        noPathProved_ = false;
        searchSeconds_ = 0.0;
        chartPath_.clear();
        pis_.restart();  // every solve() plans from the first start (the atlas may be kept)
        const ompl::base::State *startState = pis_.nextStart();
        if (startState == nullptr)
            return ompl::base::PlannerStatus::INVALID_START;
        auto *goalRegion = dynamic_cast<ompl::base::GoalSampleableRegion *>(pdef_->getGoal().get());
        if (goalRegion == nullptr || !goalRegion->canSample())
            return ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        // The goal is taken as given, not filtered by the validity checker: a goal on another
        // component of M (e.g. the other sign of det) must end with the atlas closed, "no path".
        ompl::base::State *goalState = si_->allocState();
        goalRegion->sampleGoal(goalState);
        const Eigen::VectorXd xs = toVector(startState), xg = toVector(goalState);
        si_->freeState(goalState);

        if (!fullAtlas_ || !atlas_ || atlas_->owningChart(xs) < 0)
        {
            atlas_ = makeAtlas();
            invalidTransitions_.clear();
        }
        ompl::base::State *scratch = si_->allocState();
        const bool startOk = acceptable(xs, scratch);
        si_->freeState(scratch);
        if (!startOk)
            return ompl::base::PlannerStatus::INVALID_START;
        if (!constraint_->isSatisfied(xg) || !atlas_->inDomain(xg))
            return ompl::base::PlannerStatus::INVALID_GOAL;

        // Algorithm 5.1, lines 1–3: charts at x_s and x_g (lazy), or the full atlas from x_s.
        int startChart = -1, goalChart = -1;
        if (fullAtlas_)
        {
            if (atlas_->chartCount() == 0 && atlas_->addChart(xs) < 0)
                return ompl::base::PlannerStatus::INVALID_START;
            if (!atlas_->expandAll(ptc))
                return ompl::base::PlannerStatus::TIMEOUT;
            startChart = atlas_->owningChart(xs);
            goalChart = atlas_->owningChart(xg);
        }
        else
        {
            startChart = atlas_->addChart(xs);
            if (startChart < 0)
                return ompl::base::PlannerStatus::INVALID_START;
            // A goal inside the start chart's ball, close to its tangent space (5.10), is reached
            // through that chart: a second chart there would only make a detour (none at all if
            // the goal is the start). If that segment cannot be refined, the goal gets its chart.
            const Chart &first = atlas_->chart(startChart);
            const Eigen::VectorXd s = first.psiInverse(xg);
            const bool nearStart = s.norm() <= atlas_->parameters().radius &&
                                   (xg - first.tangentPoint(s)).norm() <= atlas_->parameters().epsilon;
            goalChart = nearStart ? startChart : atlas_->addChart(xg);
            if (goalChart < 0)
                return ompl::base::PlannerStatus::INVALID_GOAL;
        }

        while (true)
        {
            bool stopped = false;
            std::vector<int> path;
            if (startChart >= 0 && goalChart >= 0)
            {
                const ompl::time::point began = ompl::time::now();
                path = search(startChart, goalChart, xg, !fullAtlas_, ptc, stopped);
                searchSeconds_ += ompl::time::seconds(ompl::time::now() - began);
            }
            if (stopped)
            {
                OMPL_INFORM("%s: stopped after %zu charts%s", getName().c_str(), atlas_->chartCount(),
                            atlas_->full() ? " (max_charts)" : "");
                return ompl::base::PlannerStatus::TIMEOUT;
            }
            if (path.empty())
            {
                // Line 35: the atlas closed without reaching the goal.
                noPathProved_ = true;
                pdef_->setSolutionNonExistenceProof(std::make_shared<AtlasClosedProof>(si_, atlas_->chartCount()));
                OMPL_INFORM("%s: no path at this resolution (%zu charts, atlas closed; %zu with blocked vertices)",
                            getName().c_str(), atlas_->chartCount(), atlas_->frontierCount());
                return ompl::base::PlannerStatus::ABORT;
            }

            // Refinement: x_s → centre of the first chart, centre → ψ_i(c/2) → centre between
            // neighbours, last centre → x_g.
            std::vector<Eigen::VectorXd> states{xs};
            bool ok = refine(path.front(), xs, atlas_->chart(path.front()).centre(), states, ptc);
            std::pair<int, int> failed{-1, -1};
            for (std::size_t k = 0; ok && k + 1 < path.size(); ++k)
            {
                const Chart &a = atlas_->chart(path[k]);
                const Chart &b = atlas_->chart(path[k + 1]);
                Eigen::VectorXd middle(a.centre().size());
                ok = atlas_->psi(path[k], 0.5 * a.psiInverse(b.centre()), middle) &&
                     refine(path[k], a.centre(), middle, states, ptc) && refine(path[k + 1], middle, b.centre(), states, ptc);
                if (!ok)
                    failed = {path[k], path[k + 1]};
            }
            if (ok)
                ok = refine(path.back(), atlas_->chart(path.back()).centre(), xg, states, ptc);
            if (!ok && ptc())
            {
                OMPL_INFORM("%s: stopped while refining the path (%zu states)", getName().c_str(), states.size());
                return ompl::base::PlannerStatus::TIMEOUT;
            }
            if (!ok && failed.first < 0 && !fullAtlas_ && goalChart == startChart && startChart >= 0)
            {
                goalChart = atlas_->addChart(xg);
                if (goalChart < 0)
                    return ompl::base::PlannerStatus::INVALID_GOAL;
                continue;
            }
            if (!ok && failed.first < 0)
            {
                OMPL_WARN("%s: the path to or from a query point could not be refined", getName().c_str());
                return ompl::base::PlannerStatus::ABORT;
            }
            if (!ok)
            {
                invalidTransitions_.insert(failed);
                invalidTransitions_.insert({failed.second, failed.first});
                continue;
            }
            if (states.size() == 1)
                states.push_back(xg);  // the goal is the start: the path still has both ends
            else
                states.back() = xg;  // its projection through the goal's chart, up to Newton's tolerance

            auto solution = std::make_shared<ompl::geometric::PathGeometric>(si_);
            ompl::base::State *s = si_->allocState();
            for (const auto &x : states)
            {
                s->as<StateType>()->copy(x);
                solution->append(s);
            }
            si_->freeState(s);
            chartPath_ = path;
            pdef_->addSolutionPath(solution, false, 0.0, getName());
            OMPL_INFORM("%s: solved with %zu charts, %zu states", getName().c_str(), atlas_->chartCount(),
                        states.size());
            return ompl::base::PlannerStatus::EXACT_SOLUTION;
        }
    }

    void AtlasPlanner::freeDataStates() const
    {
        for (ompl::base::State *s : dataStates_)
            si_->freeState(s);
        dataStates_.clear();
    }

    void AtlasPlanner::getPlannerData(ompl::base::PlannerData &data) const
    {
        ompl::base::Planner::getPlannerData(data);
        if (!atlas_)
            return;
        freeDataStates();
        for (std::size_t i = 0; i < atlas_->chartCount(); ++i)
        {
            ompl::base::State *s = si_->allocState();
            s->as<StateType>()->copy(atlas_->chart(static_cast<int>(i)).centre());
            dataStates_.push_back(s);
        }
        for (std::size_t i = 0; i < atlas_->chartCount(); ++i)
            for (int j : atlas_->chart(static_cast<int>(i)).neighbours())
                data.addEdge(ompl::base::PlannerDataVertex(dataStates_[i]), ompl::base::PlannerDataVertex(dataStates_[j]));
    }
}
