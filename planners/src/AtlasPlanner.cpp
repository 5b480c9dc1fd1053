#include "singularis/planners/AtlasPlanner.h"

#include <fstream>
#include <limits>
#include <map>
#include <queue>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/constraint/ConstrainedStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Time.h>
#include <sys/resource.h>
#include <unistd.h>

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

        /** The memory this process may use, in bytes: the physical memory (sysconf), or a lower
            limit where one is set: the control group's (a container's: cgroup v2 memory.max, v1
            memory.limit_in_bytes) or the process's own address space and data segment
            (RLIMIT_AS, RLIMIT_DATA: `ulimit -v`, `ulimit -d`); 0 if none can be read. */
        std::size_t availableMemory()
        {
            const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
            std::size_t bytes = pages > 0 && pageSize > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(pageSize) : 0;
            for (const char *file : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"})
            {
                std::ifstream in(file);
                unsigned long long limit = 0;
                if (in >> limit && limit > 0 && (bytes == 0 || limit < bytes))  // "max" reads as no number
                    bytes = static_cast<std::size_t>(limit);
            }
            for (const int resource : {RLIMIT_AS, RLIMIT_DATA})
            {
                rlimit limit{};
                if (getrlimit(resource, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
                    (bytes == 0 || limit.rlim_cur < bytes))
                    bytes = static_cast<std::size_t>(limit.rlim_cur);
            }
            return bytes;
        }

        /** The links of a std::map or std::set node (libstdc++: a colour and three pointers),
            which precede its value. */
        constexpr std::size_t kTreeNodeBytes = 4 * sizeof(void *);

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
        parameters_.maxMemory = availableMemory() / 2;
        declareParam<double>("r", this, &AtlasPlanner::setRadius, &AtlasPlanner::getRadius, "0.001:0.01:10.");
        declareParam<double>("epsilon", this, &AtlasPlanner::setEpsilon, &AtlasPlanner::getEpsilon, "0.001:0.01:10.");
        declareParam<double>("alpha", this, &AtlasPlanner::setAlpha, &AtlasPlanner::getAlpha, "0.01:0.01:1.57");
        declareParam<double>("b_max", this, &AtlasPlanner::setBMax, &AtlasPlanner::getBMax, "0.:1.:1000.");
        declareParam<unsigned>("max_charts", this, &AtlasPlanner::setMaxCharts, &AtlasPlanner::getMaxCharts,
                               "1:1000:10000000");
        declareParam<double>("delta", this, &AtlasPlanner::setDelta, &AtlasPlanner::getDelta, "0.001:0.01:1.");
        declareParam<bool>("full_atlas", this, &AtlasPlanner::setFullAtlas, &AtlasPlanner::getFullAtlas, "0,1");
        declareParam<double>("max_memory", this, &AtlasPlanner::setMaxMemory, &AtlasPlanner::getMaxMemory,
                             "0:1024:1000000000");
        declareParam<unsigned>("threads", this, &AtlasPlanner::setThreads, &AtlasPlanner::getThreads, "1:1:64");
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

    void AtlasPlanner::setMaxMemory(double megabytes)
    {
        if (!(megabytes >= 0.0 && megabytes <= 1e9))
            throw ompl::Exception(getName(), "max_memory must be between 0 (no bound) and 1e9 megabytes");
        parameters_.maxMemory = static_cast<std::size_t>(megabytes * kMegabyte);
        if (atlas_)
            atlas_->setMaxMemory(parameters_.maxMemory);
    }

    std::string AtlasPlanner::limitReached() const
    {
        if (!atlas_ || !atlas_->full())
            return {};
        return atlas_->memoryFull() ? "max_memory" : "max_charts";
    }

    void AtlasPlanner::setThreads(unsigned threads)
    {
        if (threads < 1 || threads > 64)
            throw ompl::Exception(getName(), "threads must be between 1 and 64");
        parameters_.threads = threads;
        if (atlas_)
            atlas_->setThreads(threads);  // the same atlas for any number: it is kept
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

    /** The open heap H, the costs and the search tree of one best-first search (Algorithm 5.1),
        kept while transitions found invalid are taken out of it (discard). */
    struct AtlasPlanner::SearchState
    {
        enum class Mark : unsigned char
        {
            Unseen,
            Open,
            Closed
        };
        using Entry = std::pair<double, int>;
        using Transition = std::pair<int, int>;
        using Refined = std::map<Transition, std::vector<Eigen::VectorXd>>;
        /** H, a binary heap that tells the capacity of its storage. */
        struct OpenHeap : std::priority_queue<Entry, std::vector<Entry>, std::greater<>>
        {
            std::size_t capacity() const
            {
                return c.capacity();
            }
        };

        std::vector<double> G, f;
        std::vector<int> parent;
        std::vector<Mark> mark;
        OpenHeap open;
        /** Transitions refined and checked, with their states (ψ_i(c/2) and the centre of the
            second chart last); added by remember(). */
        Refined refined;
        std::size_t refinedBytes = 0;  ///< the nodes of `refined` and the states they hold
        /** Set once a transition of a found path failed: from then on the transition into each
            popped chart is refined before the chart is closed. */
        bool checking = false;

        SearchState(std::size_t charts, int start, double fStart)
        {
            grow(charts);
            f[start] = fStart;
            mark[start] = Mark::Open;
            open.emplace(fStart, start);
        }

        void grow(std::size_t n)
        {
            if (G.size() < n)
            {
                G.resize(n, 0.0);
                f.resize(n, 0.0);
                parent.resize(n, -1);
                mark.resize(n, Mark::Unseen);
            }
        }

        /** Keeps the refined states of a transition; returns where they are kept. */
        Refined::iterator remember(const Transition &transition, std::vector<Eigen::VectorXd> states)
        {
            refinedBytes += kTreeNodeBytes + sizeof(Refined::value_type) + states.capacity() * sizeof(Eigen::VectorXd);
            for (const Eigen::VectorXd &x : states)
                refinedBytes += static_cast<std::size_t>(x.size()) * sizeof(double);
            return refined.emplace(transition, std::move(states)).first;
        }

        /** The bytes of the search's own state: G, f, parents and marks per chart, the open heap's
            storage, and the refined transitions with their states. */
        std::size_t memoryBytes() const
        {
            return (G.capacity() + f.capacity()) * sizeof(double) + parent.capacity() * sizeof(int) +
                   mark.capacity() * sizeof(Mark) + open.capacity() * sizeof(Entry) + refinedBytes;
        }

        /** Opens j with cost g through `from` if that improves it. */
        void relax(int j, int from, double g, double h)
        {
            if (mark[j] == Mark::Unseen || g < G[j])
            {
                G[j] = g;
                parent[j] = from;
                f[j] = g + h;
                mark[j] = Mark::Open;
                open.emplace(f[j], j);
            }
        }
    };

    std::size_t AtlasPlanner::invalidTransitionBytes() const
    {
        return invalidTransitions_.size() * (kTreeNodeBytes + sizeof(std::pair<int, int>));
    }

    std::size_t AtlasPlanner::searchMemoryBytes(const SearchState &state) const
    {
        return state.memoryBytes() + invalidTransitionBytes();
    }

    bool AtlasPlanner::boundAtlasMemory(std::size_t searchBytes)
    {
        const std::size_t bound = parameters_.maxMemory;
        if (bound == 0)
            return true;
        atlas_->setMaxMemory(searchBytes < bound ? bound - searchBytes : 1);
        return !atlas_->memoryFull();
    }

    bool AtlasPlanner::refineTransition(int a, int b, std::vector<Eigen::VectorXd> &states,
                                        const ompl::base::PlannerTerminationCondition &ptc) const
    {
        const Chart &ca = atlas_->chart(a);
        const Chart &cb = atlas_->chart(b);
        Eigen::VectorXd middle(ca.centre().size());
        return atlas_->psi(a, 0.5 * ca.psiInverse(cb.centre()), middle) && refine(a, ca.centre(), middle, states, ptc) &&
               refine(b, middle, cb.centre(), states, ptc);
    }

    std::vector<int> AtlasPlanner::search(SearchState &state, int goal, const Eigen::VectorXd &xGoal, bool expand,
                                          const ompl::base::PlannerTerminationCondition &ptc, bool &stopped)
    {
        using Mark = SearchState::Mark;
        std::vector<double> &G = state.G;
        std::vector<int> &parent = state.parent;
        std::vector<Mark> &mark = state.mark;
        std::size_t reportedCharts = atlas_->chartCount();
        ompl::time::point reportedAt = ompl::time::now();
        auto report = [&] {
            reportedCharts = atlas_->chartCount();
            reportedAt = ompl::time::now();
            progress_(reportedCharts, ompl::time::seconds(reportedAt - solveBegan_));
        };
        stopped = false;
        for (unsigned pops = 1; !state.open.empty(); ++pops)
        {
            const auto [fi, i] = state.open.top();  // Algorithm 5.1, line 11: ExtractMin(H)
            state.open.pop();
            if (progress_ && pops % 256 == 0 && ompl::time::seconds(ompl::time::now() - reportedAt) >= 2.0)
                report();  // no new charts for a while: transitions are being checked
            if (mark[i] != Mark::Open || fi != state.f[i])
                continue;  // a stale heap entry
            if (!boundAtlasMemory(searchMemoryBytes(state)))
            {
                stopped = true;  // the search's own state has taken what max_memory leaves
                return {};
            }
            if (state.checking && parent[i] >= 0 && !state.refined.count({parent[i], i}))
            {
                std::vector<Eigen::VectorXd> piece;
                if (!refineTransition(parent[i], i, piece, ptc))
                {
                    if (ptc())
                    {
                        stopped = true;
                        return {};
                    }
                    discard(state, parent[i], i, xGoal);
                    continue;
                }
                state.remember({parent[i], i}, std::move(piece));
            }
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
                state.grow(atlas_->chartCount());
                progressCharts_ = atlas_->chartCount();
                // A new chart may also neighbour charts closed earlier, whose costs are final:
                // relax it from them too, so that the lazily growing graph is searched as if
                // it had been there from the start.
                for (std::size_t j = before; j < atlas_->chartCount(); ++j)
                {
                    const Chart &c = atlas_->chart(static_cast<int>(j));
                    for (int k : c.neighbours())
                        if (mark[k] == Mark::Closed && !greedy_ && c.inDomain() &&
                            !invalidTransitions_.count({k, static_cast<int>(j)}))
                            state.relax(static_cast<int>(j), k, G[k] + cost_(atlas_->chart(k).centre(), c.centre()),
                                        heuristic(c.centre(), xGoal));
                }
                if (progress_ && atlas_->chartCount() >= reportedCharts + 1000)
                    report();
            }
            mark[i] = Mark::Closed;  // line 21
            const Eigen::VectorXd &xi = atlas_->chart(i).centre();
            for (int j : atlas_->chart(i).neighbours())  // lines 22–31
            {
                if (mark[j] == Mark::Closed || !atlas_->chart(j).inDomain() || invalidTransitions_.count({i, j}))
                    continue;
                const Eigen::VectorXd &xj = atlas_->chart(j).centre();
                state.relax(j, i, greedy_ ? 0.0 : G[i] + cost_(xi, xj), heuristic(xj, xGoal));
            }
        }
        return {};
    }

    void AtlasPlanner::discard(SearchState &state, int from, int to, const Eigen::VectorXd &xGoal)
    {
        using Mark = SearchState::Mark;
        invalidTransitions_.insert({from, to});
        invalidTransitions_.insert({to, from});
        // The subtree of `to` (whose parent transition was found invalid): the charts whose
        // best path used that transition. Every other chart keeps its cost, which a removed
        // transition cannot lower. A chart that is not closed has no subtree but itself.
        std::vector<int> subtree{to};
        if (state.mark[static_cast<std::size_t>(to)] == Mark::Closed)
        {
            const std::size_t n = state.mark.size();
            constexpr unsigned char Unknown = 0, Inside = 1, Outside = 2;
            std::vector<unsigned char> side(n, Unknown);
            side[static_cast<std::size_t>(to)] = Inside;
            std::vector<int> chain;
            for (std::size_t i = 0; i < n; ++i)
            {
                int c = static_cast<int>(i);
                while (c >= 0 && side[c] == Unknown)
                {
                    chain.push_back(c);
                    c = state.parent[c];
                }
                const unsigned char found = c < 0 ? Outside : side[c];
                for (int k : chain)
                    side[k] = found;
                if (found == Inside && static_cast<int>(i) != to)
                    subtree.push_back(static_cast<int>(i));
                chain.clear();
            }
        }
        for (int j : subtree)
        {
            state.mark[j] = Mark::Unseen;
            state.parent[j] = -1;
            state.f[j] = std::numeric_limits<double>::infinity();  // its heap entries are stale
        }
        // Each reopens from its best closed neighbour outside the subtree, as A* would have it.
        for (int j : subtree)
        {
            const Chart &c = atlas_->chart(j);
            if (!c.inDomain())
                continue;
            for (int k : c.neighbours())
                if (state.mark[k] == Mark::Closed && !invalidTransitions_.count({k, j}))
                    state.relax(j, k, greedy_ ? 0.0 : state.G[k] + cost_(atlas_->chart(k).centre(), c.centre()),
                                heuristic(c.centre(), xGoal));
        }
    }

    ompl::base::PlannerStatus AtlasPlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        solveBegan_ = ompl::time::now();
        const ompl::base::PlannerStatus status = plan(ptc);
        solveSeconds_ = ompl::time::seconds(ompl::time::now() - solveBegan_);
        return status;
    }

    ompl::base::PlannerStatus AtlasPlanner::noChartAt(const char *where, ompl::base::PlannerStatus status) const
    {
        OMPL_WARN("%s: no chart at the %s: F_x is not of full rank there, numerically (5.8); the scales of "
                  "the variables may be too far apart",
                  getName().c_str(), where);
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
        {
            OMPL_WARN("%s: no start state", getName().c_str());
            return ompl::base::PlannerStatus::INVALID_START;
        }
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
        boundAtlasMemory(invalidTransitionBytes());  // what a kept atlas's last search left out
        ompl::base::State *scratch = si_->allocState();
        const bool startOk = acceptable(xs, scratch);
        si_->freeState(scratch);
        if (!startOk)
        {
            OMPL_WARN("%s: the start is not on M (|F| above the tolerance), not in D or not valid", getName().c_str());
            return ompl::base::PlannerStatus::INVALID_START;
        }
        if (!constraint_->isSatisfied(xg) || !atlas_->inDomain(xg))
        {
            OMPL_WARN("%s: the goal is not on M (|F| above the tolerance) or not in D", getName().c_str());
            return ompl::base::PlannerStatus::INVALID_GOAL;
        }

        // Algorithm 5.1, lines 1–3: charts at x_s and x_g (lazy), or the full atlas from x_s.
        int startChart = -1, goalChart = -1;
        if (fullAtlas_)
        {
            if (atlas_->chartCount() == 0 && atlas_->addChart(xs) < 0)
                return noChartAt("start", ompl::base::PlannerStatus::INVALID_START);
            if (!atlas_->expandAll(ptc))
                return ompl::base::PlannerStatus::TIMEOUT;
            startChart = atlas_->owningChart(xs);
            goalChart = atlas_->owningChart(xg);
        }
        else
        {
            startChart = atlas_->addChart(xs);
            if (startChart < 0)
                return noChartAt("start", ompl::base::PlannerStatus::INVALID_START);
            // A goal inside the start chart's ball, close to its tangent space (5.10), is reached
            // through that chart: a second chart there would only make a detour (none at all if
            // the goal is the start). If that segment cannot be refined, the goal gets its chart.
            const Chart &first = atlas_->chart(startChart);
            const Eigen::VectorXd s = first.psiInverse(xg);
            const bool nearStart = s.norm() <= atlas_->parameters().radius &&
                                   (xg - first.tangentPoint(s)).norm() <= atlas_->parameters().epsilon;
            goalChart = nearStart ? startChart : atlas_->addChart(xg);
            if (goalChart < 0)
                return noChartAt("goal", ompl::base::PlannerStatus::INVALID_GOAL);
        }

        // One search, resumed after each transition found invalid (discard); the transitions
        // already refined and checked keep their states.
        std::unique_ptr<SearchState> state;
        while (true)
        {
            bool stopped = false;
            std::vector<int> path;
            if (startChart >= 0 && goalChart >= 0)
            {
                const ompl::time::point began = ompl::time::now();
                if (!state)
                    state = std::make_unique<SearchState>(atlas_->chartCount(), startChart,
                                                          heuristic(atlas_->chart(startChart).centre(), xg));
                path = search(*state, goalChart, xg, !fullAtlas_, ptc, stopped);
                searchSeconds_ += ompl::time::seconds(ompl::time::now() - began);
            }
            if (stopped)
            {
                const std::string limit = limitReached();
                OMPL_INFORM("%s: stopped after %zu charts (%.0f MB, the search %.0f MB)%s%s", getName().c_str(),
                            atlas_->chartCount(), static_cast<double>(atlas_->memoryBytes()) / kMegabyte,
                            static_cast<double>(searchMemoryBytes(*state)) / kMegabyte, limit.empty() ? "" : " by ",
                            limit.c_str());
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
                const std::pair<int, int> transition{path[k], path[k + 1]};
                auto known = state->refined.find(transition);
                if (known == state->refined.end())
                {
                    std::vector<Eigen::VectorXd> piece;
                    ok = refineTransition(path[k], path[k + 1], piece, ptc);
                    if (!ok)
                    {
                        failed = transition;
                        break;
                    }
                    known = state->remember(transition, std::move(piece));
                }
                states.insert(states.end(), known->second.begin(), known->second.end());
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
                    return noChartAt("goal", ompl::base::PlannerStatus::INVALID_GOAL);
                state.reset();
                continue;
            }
            if (!ok && failed.first < 0)
            {
                OMPL_WARN("%s: the path to or from a query point could not be refined", getName().c_str());
                return ompl::base::PlannerStatus::ABORT;
            }
            if (!ok)
            {
                discard(*state, failed.first, failed.second, xg);
                state->checking = true;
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
