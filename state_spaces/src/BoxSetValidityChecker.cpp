#include "singularis/state_spaces/BoxSetValidityChecker.h"

#include <algorithm>
#include <iterator>
#include <numeric>
#include <stdexcept>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

namespace singularis::state_spaces
{
    namespace bg = boost::geometry;
    namespace bgi = boost::geometry::index;

    namespace
    {
        constexpr int kIndexed = 4;
        using Point = bg::model::point<double, kIndexed, bg::cs::cartesian>;
        using RBox = bg::model::box<Point>;
        using Value = std::pair<RBox, int>;

        template <std::size_t... I>
        Point makePoint(const double *v, std::index_sequence<I...>)
        {
            Point p;
            (bg::set<I>(p, v[I]), ...);
            return p;
        }
    }

    struct BoxSetValidityChecker::Index
    {
        bgi::rtree<Value, bgi::rstar<16>> tree;
    };

    BoxSetValidityChecker::BoxSetValidityChecker(const ompl::base::SpaceInformationPtr &si, const solver::BoxSet &boxes,
                                                 int configurationDimension, double margin, Mode mode,
                                                 ConfigurationMap configuration)
      : ConfigurationValidityChecker(si)
      , dimension_(configurationDimension)
      , mode_(mode)
      , configuration_(std::move(configuration))
      , index_(std::make_unique<Index>())
    {
        if (!(margin >= 0.0))
            throw std::invalid_argument("the margin of a box set must be non-negative");
        for (const solver::SolutionBox &b : boxes.boxes)
        {
            if (static_cast<int>(b.box.size()) < dimension_)
                throw std::invalid_argument("a box has fewer intervals than the configuration has variables");
            Eigen::VectorXd lo(dimension_), hi(dimension_);
            for (int i = 0; i < dimension_; ++i)
            {
                lo[i] = b.box[i].lo - margin;
                hi[i] = b.box[i].hi + margin;
            }
            lo_.push_back(lo);
            hi_.push_back(hi);
        }
        // Index the variables along which the box centres spread most: they separate the boxes.
        std::vector<double> spread(dimension_, 0.0);
        for (int i = 0; i < dimension_; ++i)
        {
            double mn = 0.0, mx = 0.0;
            for (std::size_t k = 0; k < lo_.size(); ++k)
            {
                const double c = 0.5 * (lo_[k][i] + hi_[k][i]);
                mn = k ? std::min(mn, c) : c;
                mx = k ? std::max(mx, c) : c;
            }
            spread[i] = mx - mn;
        }
        std::vector<int> order(dimension_);
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return spread[a] > spread[b]; });
        indexed_.assign(order.begin(), order.begin() + std::min(dimension_, kIndexed));

        std::vector<Value> values;
        for (std::size_t k = 0; k < lo_.size(); ++k)
        {
            double l[kIndexed] = {}, h[kIndexed] = {};
            for (std::size_t d = 0; d < indexed_.size(); ++d)
            {
                l[d] = lo_[k][indexed_[d]];
                h[d] = hi_[k][indexed_[d]];
            }
            const auto seq = std::make_index_sequence<kIndexed>();
            values.emplace_back(RBox(makePoint(l, seq), makePoint(h, seq)), static_cast<int>(k));
        }
        index_->tree = bgi::rtree<Value, bgi::rstar<16>>(values.begin(), values.end());  // bulk loading
    }

    BoxSetValidityChecker::~BoxSetValidityChecker() = default;

    bool BoxSetValidityChecker::contains(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        double p[kIndexed] = {};
        for (std::size_t d = 0; d < indexed_.size(); ++d)
            p[d] = q[indexed_[d]];
        const Point point = makePoint(p, std::make_index_sequence<kIndexed>());
        for (auto it = index_->tree.qbegin(bgi::intersects(point)); it != index_->tree.qend(); ++it)
        {
            const int k = it->second;
            if ((q.head(dimension_).array() >= lo_[k].array()).all() && (q.head(dimension_).array() <= hi_[k].array()).all())
                return true;
        }
        return false;
    }

    bool BoxSetValidityChecker::isValid(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        return contains(configuration_ ? configuration_(x) : Eigen::VectorXd(x.head(dimension_))) == (mode_ == Mode::Require);
    }
}
