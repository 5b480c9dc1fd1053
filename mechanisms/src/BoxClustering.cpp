#include "singularis/mechanisms/BoxClustering.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace singularis::mechanisms
{
    namespace
    {
        class DisjointSets
        {
        public:
            explicit DisjointSets(std::size_t n) : parent_(n)
            {
                std::iota(parent_.begin(), parent_.end(), 0);
            }
            int find(int i)
            {
                while (parent_[i] != i)
                {
                    parent_[i] = parent_[parent_[i]];
                    i = parent_[i];
                }
                return i;
            }
            void unite(int a, int b)
            {
                a = find(a);
                b = find(b);
                if (a != b)
                    parent_[std::max(a, b)] = std::min(a, b);
            }

        private:
            std::vector<int> parent_;
        };

        double slack(double tolerance, double a, double b)
        {
            return tolerance * (1.0 + std::max(std::abs(a), std::abs(b)));
        }

        std::uint64_t mix(std::uint64_t h, std::int64_t v)
        {
            // splitmix64 step: cells that collide only cost extra candidate checks.
            h ^= static_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
            h ^= h >> 31;
            h *= 0xbf58476d1ce4e5b9ULL;
            return h ^ (h >> 27);
        }
    }

    std::vector<BoxCluster> clusterBoxes(const std::vector<solver::SolutionBox> &boxes, int dimensions, double tolerance)
    {
        const int n = static_cast<int>(boxes.size());
        std::vector<BoxCluster> clusters;
        if (n == 0)
            return clusters;
        const int dims = std::min<int>(dimensions, static_cast<int>(boxes.front().box.size()));

        // Grid axes: the dimensions with the most cells, i.e. the widest spread per box width.
        std::vector<double> cell(dims), low(dims), high(dims);
        for (int d = 0; d < dims; ++d)
        {
            double width = 0.0;
            low[d] = boxes[0].box[d].lo;
            high[d] = boxes[0].box[d].hi;
            for (const auto &b : boxes)
            {
                width = std::max(width, b.box[d].width());
                low[d] = std::min(low[d], b.box[d].lo);
                high[d] = std::max(high[d], b.box[d].hi);
            }
            const double pad = 2.0 * slack(tolerance, low[d], high[d]);
            cell[d] = std::max(width + pad, 1e-300);
        }
        std::vector<int> axes(dims);
        std::iota(axes.begin(), axes.end(), 0);
        std::sort(axes.begin(), axes.end(),
                  [&](int a, int b) { return (high[a] - low[a]) / cell[a] > (high[b] - low[b]) / cell[b]; });
        axes.resize(std::min(dims, 3));

        auto linked = [&](int i, int j) {
            for (int d = 0; d < dims; ++d)
            {
                const solver::Interval &a = boxes[i].box[d], &b = boxes[j].box[d];
                if (a.lo > b.hi + slack(tolerance, a.lo, b.hi) || b.lo > a.hi + slack(tolerance, b.lo, a.hi))
                    return false;
            }
            return true;
        };

        std::unordered_map<std::uint64_t, std::vector<int>> grid;
        for (int i = 0; i < n; ++i)
        {
            // A box spans one or two cells per axis (cells are wider than any box).
            std::int64_t first[3] = {0, 0, 0}, last[3] = {0, 0, 0};
            for (std::size_t a = 0; a < axes.size(); ++a)
            {
                const int d = axes[a];
                const solver::Interval &r = boxes[i].box[d];
                const double t = slack(tolerance, r.lo, r.hi);
                first[a] = static_cast<std::int64_t>(std::floor((r.lo - t - low[d]) / cell[d]));
                last[a] = static_cast<std::int64_t>(std::floor((r.hi + t - low[d]) / cell[d]));
            }
            for (std::int64_t x = first[0]; x <= last[0]; ++x)
                for (std::int64_t y = first[1]; y <= last[1]; ++y)
                    for (std::int64_t z = first[2]; z <= last[2]; ++z)
                        grid[mix(mix(mix(0, x), y), z)].push_back(i);
        }

        DisjointSets sets(static_cast<std::size_t>(n));
        const int sweep = axes.empty() ? 0 : axes[0];
        for (auto &[key, members] : grid)
        {
            std::sort(members.begin(), members.end(),
                      [&](int a, int b) { return boxes[a].box[sweep].lo < boxes[b].box[sweep].lo; });
            for (std::size_t a = 0; a < members.size(); ++a)
            {
                const solver::Interval &ra = boxes[members[a]].box[sweep];
                for (std::size_t b = a + 1; b < members.size(); ++b)
                {
                    const solver::Interval &rb = boxes[members[b]].box[sweep];
                    if (rb.lo > ra.hi + slack(tolerance, rb.lo, ra.hi))
                        break;
                    if (sets.find(members[a]) != sets.find(members[b]) && linked(members[a], members[b]))
                        sets.unite(members[a], members[b]);
                }
            }
        }

        std::vector<int> clusterOf(n, -1);
        for (int i = 0; i < n; ++i)
        {
            const int root = sets.find(i);
            if (clusterOf[root] < 0)
            {
                clusterOf[root] = static_cast<int>(clusters.size());
                clusters.emplace_back();
            }
            clusters[clusterOf[root]].boxes.push_back(i);
        }
        for (BoxCluster &c : clusters)
        {
            std::vector<double> mean(dims, 0.0);
            c.hull.assign(dims, solver::Interval{});
            for (int d = 0; d < dims; ++d)
                c.hull[d] = boxes[c.boxes.front()].box[d];
            for (const int i : c.boxes)
                for (int d = 0; d < dims; ++d)
                {
                    mean[d] += boxes[i].box[d].mid() / static_cast<double>(c.boxes.size());
                    c.hull[d].lo = std::min(c.hull[d].lo, boxes[i].box[d].lo);
                    c.hull[d].hi = std::max(c.hull[d].hi, boxes[i].box[d].hi);
                }
            double best = std::numeric_limits<double>::infinity();
            for (const int i : c.boxes)
            {
                double distance = 0.0;
                for (int d = 0; d < dims; ++d)
                    distance += std::pow(boxes[i].box[d].mid() - mean[d], 2);
                if (distance < best)
                {
                    best = distance;
                    c.centralBox = i;
                }
            }
        }
        return clusters;
    }
}
