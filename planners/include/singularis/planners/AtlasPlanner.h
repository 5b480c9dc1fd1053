#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/Planner.h>
#include <ompl/base/SolutionNonExistenceProof.h>
#include <ompl/util/Time.h>

#include "singularis/planners/Atlas.h"

namespace singularis::planners
{
    /** Transition cost C_ST(x_j, x_k) between adjacent chart centres (5.14); the default is the
        Euclidean distance in the ambient space (5.15). */
    using TransitionCost = std::function<double(const Eigen::VectorXd &, const Eigen::VectorXd &)>;
    /** Optimistic cost H_ST(x, x_g) from x to the goal (5.16); the default is C_ST(x, x_g). */
    using Heuristic = std::function<double(const Eigen::VectorXd &, const Eigen::VectorXd &)>;

    /** Proof attached to the problem definition when the atlas closed without reaching the goal:
        there is no path at this resolution (Algorithm 5.1, line 35). */
    class AtlasClosedProof final : public ompl::base::SolutionNonExistenceProof
    {
    public:
        AtlasClosedProof(const ompl::base::SpaceInformationPtr &si, std::size_t charts)
          : SolutionNonExistenceProof(si), charts_(charts)
        {
        }
        std::size_t charts() const
        {
            return charts_;
        }

    private:
        std::size_t charts_;
    };

    /** Algorithm 5.1: a best-first search on Henderson's atlas (Sect. 5.3.3), the common part of
        AtlasAStar and AtlasGBF.

        The space information must use an OMPL ConstrainedStateSpace (ProjectedStateSpace is the
        lightest; the atlas is this planner's own); D is its ambient bounds, with |b| ≤ b_max
        when b_max is set and the constraint is a SingularityFreeConstraint. Charts are created at
        the start and the goal; a chart popped from the open heap is expanded until closed, and
        its neighbours are relaxed with f = G + H_ST (A*) or f = H_ST (greedy). The chart path is
        refined: densified so that consecutive states are at most δ apart, each projected onto M
        by the ψ of the chart that owns the segment, and checked (constraint satisfied, in D,
        valid). A transition whose refinement fails is discarded and the search resumed, with the
        charts whose best path used it reopened; from then on each popped chart's transition is
        refined before the chart closes. If no open chart is left the status is ABORT with
        noPathProved() true and an AtlasClosedProof on the problem definition — "no path at this
        resolution", not a timeout; the time limit, max_charts and max_memory give TIMEOUT.

        With full_atlas, the first solve() covers the whole component of M ∩ D that holds the
        start, and every later query whose start lies in it is a graph search on the chart graph
        (milliseconds). */
    class AtlasPlanner : public ompl::base::Planner
    {
    public:
        ~AtlasPlanner() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        void setRadius(double r);
        double getRadius() const
        {
            return parameters_.radius;
        }
        void setEpsilon(double epsilon);
        double getEpsilon() const
        {
            return parameters_.epsilon;
        }
        /** Largest angle between neighbouring tangent spaces, radians (5.11). */
        void setAlpha(double alpha);
        double getAlpha() const
        {
            return parameters_.alpha;
        }
        /** Bound on |b| of a SingularityFreeConstraint; 0: the ambient bounds. */
        void setBMax(double bMax);
        double getBMax() const
        {
            return bMax_;
        }
        void setMaxCharts(unsigned maxCharts);
        unsigned getMaxCharts() const
        {
            return parameters_.maxCharts;
        }
        /** The megabyte of max_memory and of the memory reports: 2^20 bytes. */
        static constexpr double kMegabyte = 1024.0 * 1024.0;
        /** Megabytes the atlas's charts (Atlas::memoryBytes()) and the search's own state (G, f,
            parents and marks per chart, the open heap, the refined and the invalid transitions)
            may hold together before the search stops as at max_charts; 0: no bound. The atlas is
            given what the search leaves (Atlas::setMaxMemory), at each chart popped. The default
            is half the memory the process may use (the physical memory, or a lower control-group
            or RLIMIT_AS / RLIMIT_DATA limit), so that a long 6-D search stops with its atlas
            instead of being killed for lack of memory. */
        void setMaxMemory(double megabytes);
        double getMaxMemory() const
        {
            return static_cast<double>(parameters_.maxMemory) / kMegabyte;
        }
        /** The atlas limit that stopped the last solve(): "max_charts", "max_memory", or empty
            (none was reached). */
        std::string limitReached() const;
        /** Largest distance between consecutive states of the refined path. */
        void setDelta(double delta);
        double getDelta() const
        {
            return delta_;
        }
        void setFullAtlas(bool full);
        bool getFullAtlas() const
        {
            return fullAtlas_;
        }
        /** Threads that cut chart domains (Atlas::cutDomains); the atlas and path are the same
            for any number. */
        void setThreads(unsigned threads);
        unsigned getThreads() const
        {
            return parameters_.threads;
        }

        void setTransitionCost(TransitionCost cost);
        /** An empty heuristic means C_ST(x, x_g). */
        void setHeuristic(Heuristic heuristic);

        /** The last solve() closed the atlas without reaching the goal. */
        bool noPathProved() const
        {
            return noPathProved_;
        }
        /** Seconds the last solve() spent in the search of Algorithm 5.1 (lines 4–35, chart
            expansion included), without the start and goal charts and the path refinement: the
            part of the run the CuikSuite times. */
        double searchSeconds() const
        {
            return searchSeconds_;
        }
        /** Wall seconds of the last solve() as a whole, measured inside it (start and goal charts,
            search and refinement). OMPL's benchmark "time REAL" adds its own thread handling to
            this: the periodic termination-condition thread it starts sleeps in 1 ms steps, and
            joining it adds up to 1 ms to every run. */
        double solveSeconds() const
        {
            return solveSeconds_;
        }
        /** The atlas of the last solve() (null before). */
        const Atlas *atlas() const
        {
            return atlas_.get();
        }
        /** Transitions between neighbouring charts whose refinement failed, taken out of the
            atlas graph (they are kept with the atlas). */
        std::size_t discardedTransitionCount() const
        {
            return invalidTransitions_.size() / 2;
        }
        bool transitionDiscarded(int from, int to) const
        {
            return invalidTransitions_.count({from, to}) > 0;
        }
        /** Charts of the last solution, start to goal. */
        const std::vector<int> &chartPath() const
        {
            return chartPath_;
        }

        /** Called about every 1000 new charts, and every 2 s while the search goes on without new
            charts (checking transitions), with the chart count and the seconds since solve() began. */
        void setProgressCallback(std::function<void(std::size_t, double)> callback)
        {
            progress_ = std::move(callback);
        }

    protected:
        /** greedy: f = H_ST (Greedy Best-First, C_ST ≡ 0); otherwise f = G + H_ST (A*). */
        AtlasPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name, bool greedy);

    private:
        std::unique_ptr<Atlas> makeAtlas() const;
        /** solve() without its timing. */
        ompl::base::PlannerStatus plan(const ompl::base::PlannerTerminationCondition &ptc);
        /** The open heap, costs, search tree and checked transitions of one search. */
        struct SearchState;
        /** Best-first search to chart `goal` from where `state` stands (Algorithm 5.1, lines 4–31);
            expands popped charts when `expand`. Returns the chart path, empty when the open set ran
            out; sets `stopped` when ptc or max_charts interrupted it. */
        std::vector<int> search(SearchState &state, int goal, const Eigen::VectorXd &xGoal, bool expand,
                                const ompl::base::PlannerTerminationCondition &ptc, bool &stopped);
        /** Takes the transition from → to, found invalid, out of the atlas graph and the search:
            the charts whose best path used it are reopened from their best closed neighbours, the
            others keep their costs (a removed transition cannot lower them). */
        void discard(SearchState &state, int from, int to, const Eigen::VectorXd &xGoal);
        /** Warns that no chart could be made at the start or goal (`where`); returns `status`. */
        ompl::base::PlannerStatus noChartAt(const char *where, ompl::base::PlannerStatus status) const;
        /** The bytes of the invalid transitions' set, kept across the solves on one atlas. */
        std::size_t invalidTransitionBytes() const;
        /** The bytes of the search's own state and of the invalid transitions. */
        std::size_t searchMemoryBytes(const SearchState &state) const;
        /** Gives the atlas what max_memory leaves after `searchBytes`; false if its charts already
            hold that much. */
        bool boundAtlasMemory(std::size_t searchBytes);
        /** Appends the refined, checked states from the centre of chart a through ψ_a(c/2) to the
            centre of its neighbour b; false if one fails or ptc stops the refinement. */
        bool refineTransition(int a, int b, std::vector<Eigen::VectorXd> &states,
                              const ompl::base::PlannerTerminationCondition &ptc) const;
        /** Appends the refined, checked states of the segment to `states`; false if one fails or
            ptc stops the refinement. */
        bool refine(int owner, const Eigen::VectorXd &from, const Eigen::VectorXd &to, std::vector<Eigen::VectorXd> &states,
                    const ompl::base::PlannerTerminationCondition &ptc) const;
        /** x satisfies the constraint, lies in D and is valid (`scratch` holds it as a state). */
        bool acceptable(const Eigen::VectorXd &x, ompl::base::State *scratch) const;
        /** x lies in D and is valid. */
        bool validInDomain(const Eigen::VectorXd &x, ompl::base::State *scratch) const;
        void freeDataStates() const;
        double heuristic(const Eigen::VectorXd &x, const Eigen::VectorXd &goal) const;

        bool greedy_;
        AtlasParameters parameters_;
        double bMax_ = 0.0;
        double delta_ = 0.05;
        bool fullAtlas_ = false;
        TransitionCost cost_;
        Heuristic heuristic_;
        std::function<void(std::size_t, double)> progress_;

        ompl::base::ConstraintPtr constraint_;
        ompl::base::RealVectorBounds domain_{0};
        std::unique_ptr<Atlas> atlas_;
        std::set<std::pair<int, int>> invalidTransitions_;
        std::vector<int> chartPath_;
        bool noPathProved_ = false;
        double searchSeconds_ = 0.0;
        double solveSeconds_ = 0.0;
        ompl::time::point solveBegan_;
        std::atomic<std::size_t> progressCharts_{0};  ///< read by OMPL's progress thread
        mutable std::vector<ompl::base::State *> dataStates_;  ///< chart centres lent to PlannerData
    };
}
