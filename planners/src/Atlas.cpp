#include "singularis/planners/Atlas.h"

#include <algorithm>
#include <atomic>
#include <future>
#include <limits>
#include <stdexcept>
#include <system_error>

#include <Eigen/QR>
#include <nanoflann.hpp>

namespace singularis::planners
{
    namespace
    {
        /** cutDomains() shares the neighbours' cuts with other threads when they read at least
            this many vertices (a 6-D chart: hundreds of neighbours of thousands of vertices); below,
            starting the thread would cost more than it saves. */
        constexpr std::size_t kParallelCutVertices = 20000;
    }

    /** The k-d tree over chart centres (nanoflann, dynamic: centres are added one at a time). The
        centres are copied into one array, and a point's squared distance stops growing once it
        exceeds the squared search radius: a point beyond the radius is not reported anyway, and
        most points a search visits in a high-dimensional ambient space are far beyond it. */
    class Atlas::CentreIndex
    {
    public:
        /** `capacity` (the chart limit) sets the number of sub-trees nanoflann prepares, log2 of it. */
        CentreIndex(int dimension, std::size_t capacity)
          : dataset_{static_cast<std::size_t>(dimension), {}, 0.0}
          , tree_(dimension, dataset_, nanoflann::KDTreeSingleIndexAdaptorParams(16), capacity)
        {
        }

        void add(const Eigen::VectorXd &centre)
        {
            dataset_.points.insert(dataset_.points.end(), centre.data(), centre.data() + centre.size());
            const auto i = static_cast<uint32_t>(dataset_.kdtree_get_point_count() - 1);
            tree_.addPoints(i, i);
        }

        /** Charts with a centre within `radius` of x, nearest first when `sorted`. */
        void search(const double *x, double radius, std::vector<int> &out, bool sorted) const
        {
            dataset_.bound = radius * radius;
            nanoflann::RadiusResultSet<double, uint32_t> result(radius * radius, found_);
            tree_.findNeighbors(result, x, nanoflann::SearchParams(32, 0.0f, false));
            if (sorted)
                std::sort(found_.begin(), found_.end(), [](const auto &a, const auto &b) { return a.second < b.second; });
            out.clear();
            for (const auto &f : found_)
                out.push_back(static_cast<int>(f.first));
        }

    private:
        struct Dataset
        {
            std::size_t dimension;
            std::vector<double> points;  ///< the centres, one after the other
            mutable double bound = 0.0;  ///< the squared radius of the running search

            std::size_t kdtree_get_point_count() const
            {
                return points.size() / dimension;
            }
            double kdtree_get_pt(std::size_t i, std::size_t d) const
            {
                return points[i * dimension + d];
            }
            template <class Box>
            bool kdtree_get_bbox(Box &) const
            {
                return false;
            }
        };
        /** nanoflann's squared Euclidean metric, summed in blocks of 8 coordinates and stopped
            after the first block that exceeds the bound (the result then exceeds it too). */
        struct Metric
        {
            using ElementType = double;
            using DistanceType = double;
            const Dataset &data;

            explicit Metric(const Dataset &dataset) : data(dataset)
            {
            }
            double evalMetric(const double *a, uint32_t b, std::size_t size) const
            {
                const double *p = data.points.data() + static_cast<std::size_t>(b) * data.dimension;
                double sum = 0.0;
                std::size_t i = 0;
                for (; i + 8 <= size; i += 8)
                {
                    for (std::size_t k = i; k < i + 8; ++k)
                        sum += (a[k] - p[k]) * (a[k] - p[k]);
                    if (sum > data.bound)
                        return sum;
                }
                for (; i < size; ++i)
                    sum += (a[i] - p[i]) * (a[i] - p[i]);
                return sum;
            }
            template <typename U, typename V>
            double accum_dist(const U a, const V b, std::size_t) const
            {
                return (a - b) * (a - b);
            }
        };
        using Tree = nanoflann::KDTreeSingleIndexDynamicAdaptor<Metric, Dataset, -1, uint32_t>;
        Dataset dataset_;
        Tree tree_;
        mutable std::vector<std::pair<uint32_t, double>> found_;
    };

    Atlas::Atlas(ompl::base::ConstraintPtr constraint, ompl::base::RealVectorBounds domain, AtlasParameters parameters)
      : constraint_(std::move(constraint))
      , domain_(std::move(domain))
      , parameters_(parameters)
      , ambient_(static_cast<int>(constraint_->getAmbientDimension()))
      , manifold_(static_cast<int>(constraint_->getManifoldDimension()))
    {
        if (static_cast<int>(domain_.low.size()) != ambient_)
            throw std::invalid_argument("the atlas domain must have one range per ambient coordinate");
        if (!(parameters_.radius > 0.0) || !(parameters_.epsilon > 0.0) || !(parameters_.alpha > 0.0) ||
            !(parameters_.alpha < M_PI / 2.0))
            throw std::invalid_argument("the atlas needs r > 0, epsilon > 0 and 0 < alpha < pi/2");
        index_ = std::make_unique<CentreIndex>(ambient_, std::max<std::size_t>(parameters_.maxCharts, 2));
        newtonRhs_.resize(ambient_);
        newtonStep_.resize(ambient_);
        tangentPoint_.resize(ambient_);
        jacobian_.resize(ambient_ - manifold_, ambient_);
    }

    Atlas::~Atlas() = default;

    bool Atlas::inDomain(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        for (int i = 0; i < ambient_; ++i)
            if (!(x[i] >= domain_.low[i] && x[i] <= domain_.high[i]))
                return false;
        return true;
    }

    bool Atlas::tangentBasis(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::MatrixXd &basis) const
    {
        // The last n columns of Q in F_xᵀ = QR span the null space of F_x: T_xM.
        constraint_->jacobian(x, jacobian_);
        if (!jacobian_.allFinite())
            return false;
        qr_.compute(jacobian_.transpose());
        const auto diagonal = qr_.matrixQR().diagonal().cwiseAbs();
        if (diagonal.minCoeff() <= 1e-12 * std::max(1.0, diagonal.maxCoeff()))
            return false;
        basis.setZero(ambient_, manifold_);
        basis.bottomRows(manifold_).setIdentity();
        basis.applyOnTheLeft(qr_.householderQ());
        return true;
    }

    bool Atlas::tangentBasis(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::MatrixXd &parent,
                             Eigen::MatrixXd &basis) const
    {
        const int k = ambient_ - manifold_;
        if (!factoriseNewtonMatrix(x, parent, lu_))
            return false;
        const auto pivots = lu_.matrixLU().diagonal().cwiseAbs();
        if (pivots.minCoeff() <= 1e-12 * std::max(1.0, pivots.maxCoeff()))
            return false;
        basis.resize(ambient_, manifold_);
        for (int c = 0; c < manifold_; ++c)
            lu_.solveUnit(k + c, basis.col(c));
        thinQr_.compute(basis);
        basis.setIdentity();
        basis.applyOnTheLeft(thinQr_.householderQ());
        return true;
    }

    bool Atlas::factoriseNewtonMatrix(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::MatrixXd &basis,
                                      solver::DenseLu &lu) const
    {
        Eigen::MatrixXd &matrix = lu.storage(ambient_);
        constraint_->jacobian(x, matrix.topRows(ambient_ - manifold_));
        matrix.bottomRows(manifold_) = basis.transpose();
        const bool finite = matrix.topRows(ambient_ - manifold_).allFinite();
        lu.computeInPlace();
        return finite;
    }

    int Atlas::addChart(const Eigen::Ref<const Eigen::VectorXd> &x)
    {
        Eigen::MatrixXd basis;
        if (!tangentBasis(x, basis))
            return -1;
        return insertChart(x, std::move(basis));
    }

    int Atlas::insertChart(const Eigen::VectorXd &x, Eigen::MatrixXd basis)
    {
        const int j = static_cast<int>(charts_.size());
        charts_.emplace_back(x, std::move(basis), parameters_.radius, inDomain(x));
        index_->add(charts_.back().centre());
        // Candidate neighbours: centres within 2r, the balls of both charts may intersect.
        index_->search(charts_.back().centre().data(), 2.0 * parameters_.radius, near_, false);
        // The candidates that face j, kept in coordinations_ (whose vectors are reused).
        coordinationCount_ = 0;
        for (int i : near_)
        {
            if (i == j)
                continue;
            if (coordinationCount_ == coordinations_.size())
                coordinations_.emplace_back();
            if (facing(i, j, coordinations_[coordinationCount_]))
            {
                coordinations_[coordinationCount_].memory = charts_[i].memoryBytes();
                ++coordinationCount_;
            }
        }
        cutDomains(j);
        for (std::size_t k = 0; k < coordinationCount_; ++k)
        {
            const Coordination &c = coordinations_[k];
            if (c.cutA || c.cutB)
            {
                charts_[c.chart].addNeighbour(j);
                charts_[j].addNeighbour(c.chart);
            }
            memory_ = memory_ + charts_[c.chart].memoryBytes() - c.memory;  // may shrink (Polytope::widen)
        }
        memory_ += charts_[j].memoryBytes() + static_cast<std::size_t>(ambient_) * sizeof(double);
        return j;
    }

    std::vector<int> Atlas::nearCharts(const Eigen::Ref<const Eigen::VectorXd> &x, double radius) const
    {
        std::vector<int> found;
        index_->search(x.data(), radius, found, true);
        return found;
    }

    bool Atlas::facing(int i, int j, Coordination &c) const
    {
        const Chart &a = charts_[i];
        const Chart &b = charts_[j];
        Eigen::VectorXd &d = newtonStep_;
        d = b.centre() - a.centre();
        c.chart = i;
        c.ca.noalias() = a.basis().transpose().lazyProduct(d);
        c.cb.noalias() = -b.basis().transpose().lazyProduct(d);
        const double r = parameters_.radius;
        if (c.ca.norm() >= 2.0 * r && c.cb.norm() >= 2.0 * r)
            return false;
        // Both centres must lie near the other's tangent space: close in R^m but on different
        // sheets of M (far along M) are not neighbours. 4ε bounds the normal deviation of a
        // same-sheet neighbour at 2r when a step of r deviates by at most ε (5.10). The normal
        // part of d has squared length ‖d‖² − ‖c‖².
        const double sheet = 4.0 * parameters_.epsilon, d2 = d.squaredNorm();
        return !(d2 - c.ca.squaredNorm() > sheet * sheet || d2 - c.cb.squaredNorm() > sheet * sheet);
    }

    void Atlas::cutDomains(int j)
    {
        // The hyperplane through ∂B_i ∩ ∂B_j^i: s·c = ‖c‖²/2 (equal radii). Chart j's domain
        // takes its cuts in the order of the candidates; each neighbour's domain takes one cut,
        // independent of all others, so that these may be shared among threads.
        const double r = parameters_.radius;
        std::atomic<std::size_t> next{0};
        auto cutNeighbours = [this, r, &next](Polytope::Workspace &ws) {
            for (std::size_t k; (k = next.fetch_add(1)) < coordinationCount_;)
            {
                Coordination &c = coordinations_[k];
                c.cutA = c.ca.norm() < 2.0 * r && charts_[c.chart].domain().cut(c.ca, 0.5 * c.ca.squaredNorm(), ws);
            }
        };
        std::vector<std::future<void>> helpers;
        std::size_t work = 0;  // vertices the neighbours' cuts read, counted only if they may be shared
        for (std::size_t k = 0; parameters_.threads > 1 && k < coordinationCount_; ++k)
            work += charts_[coordinations_[k].chart].domain().vertexCount();
        if (work >= kParallelCutVertices)
        {
            helperWorkspaces_.resize(parameters_.threads - 1);
            try
            {
                for (Polytope::Workspace &ws : helperWorkspaces_)
                    helpers.push_back(std::async(std::launch::async, cutNeighbours, std::ref(ws)));
            }
            catch (const std::system_error &)
            {
                // No thread to be had: the threads started, and this one, do the rest.
            }
            sharedCuts_ += helpers.empty() ? 0 : 1;
        }
        Polytope &own = charts_[j].domain();
        for (std::size_t k = 0; k < coordinationCount_; ++k)
        {
            Coordination &c = coordinations_[k];
            c.cutB = c.cb.norm() < 2.0 * r && own.cut(c.cb, 0.5 * c.cb.squaredNorm(), cutWorkspace_);
        }
        cutNeighbours(cutWorkspace_);
        for (std::future<void> &h : helpers)
            h.get();
    }

    bool Atlas::psi(int chart, const Eigen::Ref<const Eigen::VectorXd> &s, Eigen::Ref<Eigen::VectorXd> x) const
    {
        const Chart &c = charts_[chart];
        tangentPoint_ = c.centre();  // Eq. (5.6): x_j^i = x_i + Φ_i s
        tangentPoint_.noalias() += c.basis().lazyProduct(s);
        x = tangentPoint_;
        return project(chart, s, x);
    }

    bool Atlas::psi(int chart, const Eigen::Ref<const Eigen::VectorXd> &s, const Eigen::Ref<const Eigen::VectorXd> &near,
                    Eigen::Ref<Eigen::VectorXd> x) const
    {
        const Chart &c = charts_[chart];
        tangentPoint_ = c.centre();
        tangentPoint_.noalias() += c.basis().lazyProduct(s);
        // near + Φ_i(s − Φ_iᵀ(near − x_i)) satisfies the chart equation of (5.7) exactly.
        newtonStep_ = tangentPoint_ - near;
        x = near;
        chartStep_.noalias() = c.basis().transpose().lazyProduct(newtonStep_);
        x.noalias() += c.basis().lazyProduct(chartStep_);
        return project(chart, s, x);
    }

    bool Atlas::project(int chart, const Eigen::Ref<const Eigen::VectorXd> &s, Eigen::Ref<Eigen::VectorXd> x) const
    {
        const Chart &c = charts_[chart];
        const int k = ambient_ - manifold_;
        if (chordChart_ != chart)
        {
            // The chord variant of (5.8): [F_x(x_i); Φ_iᵀ] factorised once per chart.
            factoriseNewtonMatrix(c.centre(), c.basis(), chordLu_);
            chordChart_ = chart;
        }
        const double tolerance = constraint_->getTolerance();
        const double divergence = 4.0 * parameters_.radius + s.norm();
        const solver::DenseLu *matrix = &chordLu_;
        bool fresh = false;  // the matrix was factorised where the last step started
        double previous = std::numeric_limits<double>::infinity();
        for (unsigned iteration = 0; iteration <= parameters_.newtonIterations; ++iteration)
        {
            // Eq. (5.7): F(x) = 0 and Φ_iᵀ(x − x_j^i) = 0.
            constraint_->function(x, newtonRhs_.head(k));
            newtonStep_ = x - tangentPoint_;
            newtonRhs_.tail(manifold_).noalias() = c.basis().transpose().lazyProduct(newtonStep_);
            double residual = newtonRhs_.norm();
            if (!std::isfinite(residual))
                return false;
            if (residual <= tolerance)
                return true;
            if (iteration == parameters_.newtonIterations)
                break;
            // A factorised matrix is kept while it gains a factor 10 per step (the chord
            // iteration, from the chart's own matrix first); otherwise it is replaced by Newton's
            // (5.8) [F_x(x); Φ_iᵀ] Δx = −[F; Φ_iᵀ(x − x_j^i)], at x or, if a step with an older
            // matrix went uphill, at the point that step started from.
            if (iteration > 0 && !(residual < 0.1 * previous))
            {
                if (!fresh && !(residual < previous))
                {
                    x = stepStart_;
                    newtonRhs_ = stepStartRhs_;
                    residual = previous;
                }
                factoriseNewtonMatrix(x, c.basis(), lu_);
                matrix = &lu_;
                fresh = true;
            }
            else
                fresh = false;
            previous = residual;
            stepStart_ = x;
            stepStartRhs_ = newtonRhs_;
            newtonStep_ = newtonRhs_;
            matrix->solveInPlace(newtonStep_);
            x -= newtonStep_;
            newtonStep_ = x - tangentPoint_;
            if (!(newtonStep_.norm() <= divergence))
                return false;
        }
        return false;
    }

    bool Atlas::expand(int i, const ompl::base::PlannerTerminationCondition &ptc)
    {
        const double r = parameters_.radius;
        const double minCosine = std::cos(parameters_.alpha);
        Eigen::VectorXd x(ambient_);
        Eigen::MatrixXd basis;
        while (true)
        {
            if (!charts_[i].inDomain())
                return true;
            const int v = charts_[i].domain().exteriorVertex(r);
            if (v < 0)
                return true;
            if (ptc() || full())
                return false;
            const Eigen::VectorXd vertex = charts_[i].domain().vertex(static_cast<std::size_t>(v));
            const Eigen::VectorXd direction = vertex.normalized();
            bool accepted = false;
            double step = r;
            for (int halving = 0; halving <= parameters_.maxHalvings && !accepted; ++halving, step *= 0.5)
            {
                // Eq. (5.9): s_j = α s/‖s‖, then (5.6)–(5.8).
                const Eigen::VectorXd s = step * direction;
                if (!psi(i, s, x))
                    continue;
                // Eq. (5.10): the tangent space stays close to M.
                if ((x - charts_[i].tangentPoint(s)).norm() > parameters_.epsilon)
                    continue;
                // Eq. (5.11): neighbouring tangent spaces are nearly parallel.
                if (!tangentBasis(x, charts_[i].basis(), basis))
                    continue;
                accepted = std::abs((charts_[i].basis().transpose() * basis).determinant()) >= minCosine;
            }
            if (accepted)
                insertChart(x, basis);
            else
                ++failedExpansions_;
            // The new neighbour's hyperplane cuts the vertex off; if it did not (or expansion
            // failed), block it so that the chart can close.
            Polytope &domain = charts_[i].domain();
            for (std::size_t w = 0; w < domain.vertexCount(); ++w)
                if (domain.vertex(w) == vertex && !domain.blocked(w))
                    domain.block(w);
        }
    }

    bool Atlas::expandAll(const ompl::base::PlannerTerminationCondition &ptc)
    {
        for (; nextOpen_ < charts_.size(); ++nextOpen_)
            if (!expand(static_cast<int>(nextOpen_), ptc))
                return false;
        return true;
    }

    int Atlas::owningChart(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        const double r = parameters_.radius;
        const std::vector<int> near = nearCharts(x, r * std::sqrt(static_cast<double>(manifold_)) + parameters_.epsilon);
        int fallback = -1;
        for (int k : near)
        {
            const Chart &c = charts_[k];
            const Eigen::VectorXd s = c.psiInverse(x);
            if ((x - c.tangentPoint(s)).norm() > parameters_.epsilon)
                continue;
            if (c.domain().contains(s, 1e-9 * r))
                return k;
            if (fallback < 0 && s.norm() <= r)
                fallback = k;
        }
        return fallback;
    }

    bool Atlas::refineSegment(int owner, const Eigen::Ref<const Eigen::VectorXd> &from,
                              const Eigen::Ref<const Eigen::VectorXd> &to, double delta,
                              std::vector<Eigen::VectorXd> &points, const ompl::base::PlannerTerminationCondition &ptc) const
    {
        const Eigen::VectorXd start = from;
        const Eigen::VectorXd direction = to - from;
        const Eigen::VectorXd end = to;
        const bool endOnM = constraint_->isSatisfied(end);
        // At most 2^53 pieces, where doubles still count them exactly (ptc stops far sooner).
        const auto pieces = static_cast<long long>(std::max(1.0, std::min(std::ceil(direction.norm() / delta), 9.0e15)));
        // Newton starts from the parabola through the three previous points (equal steps in t),
        // two orders closer to M than the previous point itself (the secant on the second step).
        Eigen::VectorXd previous = start, before = start, earlier = start, near(ambient_);
        for (long long k = 1; k <= pieces; ++k)
        {
            if (ptc())
                return false;
            const double t0 = static_cast<double>(k - 1) / static_cast<double>(pieces);
            const double t1 = static_cast<double>(k) / static_cast<double>(pieces);
            if (k > 2)
                near = 3.0 * (previous - before) + earlier;
            else if (k > 1)
                near = 2.0 * previous - before;
            else
                near = previous;
            if (!refineInterval(owner, start, direction, t0, previous, near, t1, delta, 0, points,
                                k == pieces && endOnM ? &end : nullptr))
                return false;
            earlier.swap(before);
            before.swap(previous);
            previous = points.back();
        }
        return true;
    }

    bool Atlas::refineInterval(int owner, const Eigen::VectorXd &from, const Eigen::VectorXd &direction, double t0,
                               const Eigen::VectorXd &x0, const Eigen::VectorXd &near, double t1, double delta,
                               int depth, std::vector<Eigen::VectorXd> &points, const Eigen::VectorXd *end) const
    {
        const Chart &c = charts_[owner];
        Eigen::VectorXd x1(ambient_);
        if (end != nullptr)
            x1 = *end;
        else if (!psi(owner, c.psiInverse(from + t1 * direction), near, x1))
            return false;
        if ((x1 - x0).norm() <= delta)
        {
            points.push_back(std::move(x1));
            return true;
        }
        if (depth >= 12)
            return false;
        const double tm = 0.5 * (t0 + t1);
        if (!refineInterval(owner, from, direction, t0, x0, x0, tm, delta, depth + 1, points, nullptr))
            return false;
        const Eigen::VectorXd xm = points.back();
        return refineInterval(owner, from, direction, tm, xm, xm, t1, delta, depth + 1, points, end);
    }

    std::size_t Atlas::frontierCount() const
    {
        return static_cast<std::size_t>(std::count_if(charts_.begin(), charts_.end(), [](const Chart &c) { return c.frontier(); }));
    }
}
