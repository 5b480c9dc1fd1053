#include "singularis/solver/BranchAndPrune.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "singularis/solver/AffineElimination.h"
#include "singularis/solver/HC4.h"
#include "singularis/solver/IntervalArithmetic.h"
#include "singularis/solver/IntervalEvaluation.h"
#include "singularis/solver/LinearRelaxation.h"
#include "singularis/solver/NewtonCertification.h"
#include "singularis/solver/QuadraticForm.h"

namespace singularis::solver
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        /** Safety cap on the shrink iterations of one box (each must reduce the volume by 1 − ρ). */
        constexpr int kMaxShrinks = 200;

        /** What processing one box (lines 5–14 of Algorithm 3.1) produced. */
        struct Outcome
        {
            enum class Type
            {
                Empty,
                Solution,
                Split
            } type = Type::Empty;
            Box first;   ///< the solution box, or the first half
            Box second;  ///< the second half
            LPBasis basis;  ///< final LP basis, the warm start of both halves
            bool certified = false;
            long lps = 0;
            long lpsFailed = 0;
            long lpIterations = 0;
        };

        /** The contractors and the branching rule: a pure function from a box to its outcome, so
            that the search tree, and hence the solution set, is the same for any thread count. */
        class Pruner
        {
        public:
            /** \e elimination, when given, is the one whose reduced system \e system is: the size
                of a box then includes the sides of the eliminated variables. */
            Pruner(const System &system, const BranchAndPruneOptions &options, const AffineElimination *elimination)
                : system_(system), options_(options), elimination_(elimination), form_(system), hc4_(form_),
                  n_(system.numVariables())
            {
                if (options.linearRelaxation)
                {
                    LinearRelaxationOptions lp;
                    lp.maxIterations = options.lpIterationLimit;
                    lp.minWidth = options.lpWidthRatio * options.sigma;
                    lp_ = std::make_unique<LinearRelaxation>(form_, lp);
                }
                for (std::size_t i = 0; i < n_; ++i)
                    if (!system.variable(static_cast<int>(i)).auxiliary)
                        sized_.push_back(i);
                if (options.smear)
                    for (const auto &eq : system.equations())
                        for (int v : eq.function.variables())
                            derivatives_.push_back({v, eq.function.derivative(v)});
            }

            const QuadraticForm &form() const
            {
                return form_;
            }

            struct Workspace
            {
                std::unique_ptr<ContractorWorkspace> hc4;
                std::unique_ptr<ContractorWorkspace> lp;
                std::vector<double> widths;     ///< sides before the current shrink
                std::vector<double> smear;
                long lpsReported = 0;
                long lpsFailedReported = 0;
                long iterationsReported = 0;
            };

            Workspace createWorkspace() const
            {
                Workspace ws;
                ws.hc4 = hc4_.createWorkspace();
                if (lp_)
                    ws.lp = lp_->createWorkspace();
                ws.widths.resize(n_);
                ws.smear.resize(n_);
                return ws;
            }

            /** Volume(B) / Volume(B_p) over the sides that were not degenerate in B_p (Sect. 3.3.3),
                \e widths holding the side lengths of B_p. */
            double volumeRatio(const Box &box, const std::vector<double> &widths) const
            {
                double ratio = 1.0;
                for (std::size_t i = 0; i < n_; ++i)
                    if (widths[i] > 0.0)
                        ratio *= box[i].width() / widths[i];
                return ratio;
            }

            /** Widest side over the system's own variables but the auxiliary ones (Size(B) of
                Algorithm 3.1), the eliminated ones included. */
            double size(const Box &box) const
            {
                double s = 0.0;
                for (const std::size_t i : sized_)
                    s = std::max(s, box[i].width());
                if (elimination_)
                {
                    int contributor = 0;
                    s = std::max(s, elimination_->widestEliminatedSide(box, contributor));
                }
                return s;
            }

            Outcome process(Box box, const LPBasis &basis, Workspace &ws) const
            {
                Outcome out;
                if (lp_)
                    LinearRelaxation::setWarmStart(*ws.lp, basis);
                bool empty = hc4_.contract(box, *ws.hc4) == Contraction::Empty;
                bool relax = lp_ != nullptr;
                for (int shrink = 0; !empty && relax && size(box) > options_.sigma && shrink < kMaxShrinks; ++shrink)
                {
                    // One ShrinkBox: the LP relaxation, then HC4 to carry its bounds over to the
                    // non-polynomial relations (HC4 also opens the first shrink, cheaply).
                    for (std::size_t i = 0; i < n_; ++i)
                        ws.widths[i] = box[i].width();
                    empty = lp_->contract(box, *ws.lp) == Contraction::Empty ||
                            hc4_.contract(box, *ws.hc4) == Contraction::Empty;
                    relax = volumeRatio(box, ws.widths) <= options_.rho;
                    LinearRelaxation::resume(*ws.lp);
                }
                if (lp_)
                {
                    const auto &c = LinearRelaxation::counters(*ws.lp);
                    out.lps = c.lpsSolved - ws.lpsReported;
                    out.lpsFailed = c.lpsFailed - ws.lpsFailedReported;
                    out.lpIterations = c.iterations - ws.iterationsReported;
                    ws.lpsReported = c.lpsSolved;
                    ws.lpsFailedReported = c.lpsFailed;
                    ws.iterationsReported = c.iterations;
                    out.basis = LinearRelaxation::finalBasis(*ws.lp);
                }
                if (empty)
                    return out;
                if (size(box) <= options_.sigma)
                {
                    out.type = Outcome::Type::Solution;
                    out.first.assign(box.begin(), box.begin() + static_cast<std::ptrdiff_t>(n_));
                    out.certified = options_.certify && certifyByNewton(system_, out.first);
                    return out;
                }
                const std::size_t k = splitVariable(box, ws);
                const double mid = box[k].mid();
                out.type = Outcome::Type::Split;
                out.first = box;
                out.second = std::move(box);
                out.first[k].hi = mid;
                out.second[k].lo = mid;
                return out;
            }

        private:
            /** The widest original variable, or the one of largest smear max_i |∂f_i/∂x_j|·w_j among
                those wider than σ; auxiliaries (of the quadratic form, or marked so in the system)
                are never bisected. When an eliminated variable is wider, the kept variable that
                contributes most to its side. Called only when size(box) > σ, so sized_ is not empty. */
            std::size_t splitVariable(const Box &box, Workspace &ws) const
            {
                std::size_t widest = sized_.front();
                for (const std::size_t i : sized_)
                    if (box[i].width() > box[widest].width())
                        widest = i;
                if (elimination_)
                {
                    int contributor = 0;
                    if (elimination_->widestEliminatedSide(box, contributor) > box[widest].width())
                        return static_cast<std::size_t>(contributor);
                }
                if (!options_.smear)
                    return widest;
                std::fill(ws.smear.begin(), ws.smear.end(), 0.0);
                for (const auto &[v, d] : derivatives_)
                {
                    const auto j = static_cast<std::size_t>(v);
                    const double s = magnitude(evaluateInterval(d, box)) * box[j].width();
                    if (std::isfinite(s))
                        ws.smear[j] = std::max(ws.smear[j], s);
                }
                std::size_t best = widest;
                for (const std::size_t i : sized_)
                    if (box[i].width() > options_.sigma && ws.smear[i] > ws.smear[best])
                        best = i;
                return best;
            }

            const System &system_;
            const BranchAndPruneOptions &options_;
            const AffineElimination *elimination_;
            QuadraticForm form_;
            HC4 hc4_;
            std::unique_ptr<LinearRelaxation> lp_;
            std::size_t n_;
            std::vector<std::pair<int, Expression>> derivatives_;
            std::vector<std::size_t> sized_;  ///< the variables that are not auxiliary
        };

        bool lexicographicallyLess(const Box &a, const Box &b)
        {
            for (std::size_t i = 0; i < a.size(); ++i)
            {
                if (a[i].lo != b[i].lo)
                    return a[i].lo < b[i].lo;
                if (a[i].hi != b[i].hi)
                    return a[i].hi < b[i].hi;
            }
            return false;
        }

        /** Supervisor/worker driver (Sect. 3.3.4): the pending boxes P in a shared stack, the
            solution boxes S, counters, and the stop request of a limit. */
        struct Search
        {
            std::mutex mutex;
            std::condition_variable work;  ///< a box was queued, or the search ends
            std::condition_variable done;  ///< wakes the supervisor early
            struct Pending
            {
                Box box;
                LPBasis basis;  ///< the parent's final LP basis
            };
            std::vector<Pending> pending;
            std::vector<SolutionBox> solutions;
            SolverStats stats;
            int busy = 0;
            bool stop = false;
            std::exception_ptr error;  ///< the first exception of a worker, rethrown by the caller

            bool finished() const
            {
                return stop || (pending.empty() && busy == 0);
            }
        };

        void runWorker(const Pruner &pruner, const BranchAndPruneOptions &options, Search &search)
        {
            Pruner::Workspace ws = pruner.createWorkspace();
            std::unique_lock<std::mutex> lock(search.mutex);
            while (true)
            {
                search.work.wait(lock, [&] { return search.finished() || !search.pending.empty(); });
                if (search.finished())
                    break;
                if (options.maxBoxes > 0 && search.stats.boxesProcessed >= options.maxBoxes)
                {
                    search.stop = true;
                    break;
                }
                Search::Pending next = std::move(search.pending.back());
                search.pending.pop_back();
                ++search.busy;
                ++search.stats.boxesProcessed;
                lock.unlock();
                Outcome out;
                try
                {
                    out = pruner.process(std::move(next.box), next.basis, ws);
                }
                catch (...)
                {
                    lock.lock();
                    --search.busy;
                    if (!search.error)
                        search.error = std::current_exception();
                    search.stop = true;
                    break;
                }
                lock.lock();
                --search.busy;
                search.stats.lpsSolved += out.lps;
                search.stats.lpsFailed += out.lpsFailed;
                search.stats.lpIterations += out.lpIterations;
                switch (out.type)
                {
                    case Outcome::Type::Empty:
                        ++search.stats.emptyBoxes;
                        break;
                    case Outcome::Type::Solution:
                        ++search.stats.solutionBoxes;
                        search.stats.certifiedBoxes += out.certified ? 1 : 0;
                        search.solutions.push_back({std::move(out.first), out.certified});
                        break;
                    case Outcome::Type::Split:
                        // Depth first: the first half is processed next.
                        search.pending.push_back({std::move(out.second), out.basis});
                        search.pending.push_back({std::move(out.first), std::move(out.basis)});
                        break;
                }
                if (search.finished())
                    break;
                search.work.notify_all();
            }
            search.work.notify_all();
            search.done.notify_all();
        }

        /** Algorithm 3.1 on \e system, the reduced system of \e elimination when it is given;
            the solution boxes are over \e system's variables, unsorted. */
        BoxSet solve(const System &system, const BranchAndPruneOptions &options, const AffineElimination *elimination)
        {
            const auto start = Clock::now();
            const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
            BoxSet result;
            const Pruner pruner(system, options, elimination);
            Search search;
            const Box &initial = pruner.form().initialBox();
            if (std::none_of(initial.begin(), initial.end(), [](const Interval &x) { return isEmpty(x); }))
                search.pending.push_back({initial, {}});

            const unsigned threads = std::max(1U, options.threads);
            std::vector<std::thread> workers;
            for (unsigned t = 0; t < threads; ++t)
                workers.emplace_back(runWorker, std::cref(pruner), std::cref(options), std::ref(search));

            // The supervisor: limits, interruption and progress, from this thread only.
            double nextProgress = options.progressInterval;
            {
                std::unique_lock<std::mutex> lock(search.mutex);
                while (!search.finished())
                {
                    double wait = 0.05;
                    if (options.progress)
                        wait = std::min(wait, std::max(0.0, nextProgress - elapsed()));
                    if (std::isfinite(options.timeLimit))
                        wait = std::min(wait, std::max(0.0, options.timeLimit - elapsed()));
                    search.done.wait_for(lock, std::chrono::duration<double>(wait));
                    if (search.finished())
                        break;
                    const double now = elapsed();
                    if (now >= options.timeLimit || (options.interrupt && options.interrupt->load()))
                    {
                        search.stop = true;
                        search.work.notify_all();
                        break;
                    }
                    if (options.progress && now >= nextProgress)
                    {
                        SolverStats snapshot = search.stats;
                        snapshot.timeSeconds = now;
                        const long pending = static_cast<long>(search.pending.size());
                        lock.unlock();
                        options.progress(snapshot, pending);
                        lock.lock();
                        nextProgress = now + options.progressInterval;
                    }
                }
            }
            for (auto &w : workers)
                w.join();
            if (search.error)
                std::rethrow_exception(search.error);

            result.stats = search.stats;
            result.stats.pendingBoxes = static_cast<long>(search.pending.size());
            result.stats.complete = search.pending.empty();
            result.stats.timeSeconds = elapsed();
            result.boxes = std::move(search.solutions);
            for (const Search::Pending &p : search.pending)
                result.pending.emplace_back(p.box.begin(), p.box.begin() + static_cast<std::ptrdiff_t>(system.numVariables()));
            return result;
        }
    }  // namespace

    BoxSet branchAndPrune(const System &system, const BranchAndPruneOptions &options)
    {
        const auto start = Clock::now();
        std::unique_ptr<AffineElimination> elimination;
        if (options.eliminateAffine)
            elimination = std::make_unique<AffineElimination>(system);
        BoxSet result;
        if (elimination && elimination->numEliminated() > 0)
        {
            result = solve(elimination->reduced(), options, elimination.get());
            for (auto &b : result.boxes)
                b.box = elimination->expand(b.box);
            for (Box &b : result.pending)
                b = elimination->expand(b);
            result.stats.eliminatedVariables = static_cast<long>(elimination->numEliminated());
        }
        else
            result = solve(system, options, nullptr);
        result.variables = system.variableNames();
        std::sort(result.boxes.begin(), result.boxes.end(),
                  [](const SolutionBox &a, const SolutionBox &b) { return lexicographicallyLess(a.box, b.box); });
        std::sort(result.pending.begin(), result.pending.end(), lexicographicallyLess);
        result.stats.timeSeconds = std::chrono::duration<double>(Clock::now() - start).count();
        return result;
    }
}
