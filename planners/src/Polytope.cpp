#include "singularis/planners/Polytope.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace singularis::planners
{
    namespace
    {
        /** Faces common to two sorted lists (a merge without data-dependent branches). */
        int commonFaces(const int *i, const int *iEnd, const int *j, const int *jEnd)
        {
            int count = 0;
            while (i != iEnd && j != jEnd)
            {
                const int a = *i, b = *j;
                count += a == b;
                i += a <= b;
                j += b <= a;
            }
            return count;
        }

        /** The sorted lists a and b, each without its entry at skipA / skipB, are equal (both have
            count entries then). */
        bool sameFacesBut(const int *a, int skipA, const int *b, int skipB, int count)
        {
            for (int i = 0, j = 0, k = 0; k < count; ++i, ++j, ++k)
            {
                i += i == skipA;
                j += j == skipB;
                if (a[i] != b[j])
                    return false;
            }
            return true;
        }

        /** A face id's term in the keys of face sets (splitmix64's finaliser: sums of such terms
            collide for different sets with probability about 2^−64). */
        std::uint64_t faceHash(int face)
        {
            auto z = static_cast<std::uint64_t>(face) + 0x9e3779b97f4a7c15ULL;
            z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
            z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
            return z ^ (z >> 31);
        }

        /** Beyond this many faces a (degenerate) vertex is compared with every other one instead of
            hashing its C(faces − 1, n − 2) subsets. */
        constexpr int kMaxHashedFaces = 12;

        /** Up to this many vertices on the new face every pair is tested directly. */
        constexpr int kAllPairs = 16;

        /** a·v − β for the `count` points v of dimension N (N + N % 2 doubles apart), in a loop the
            compiler unrolls (Eigen's dynamic-size dot product costs more in set-up than in
            arithmetic at these sizes); true when one exceeds the tolerance. */
        template <int N>
        bool signedDistances(const double *a, double beta, double tolerance, const double *points, std::size_t count,
                             double *distance)
        {
            constexpr int stride = N + (N & 1);
            double normal[N];  // in registers: the stores to `distance` might alias `a`
            std::copy(a, a + N, normal);
            bool anyOut = false;
            for (std::size_t i = 0; i < count; ++i, points += stride)
            {
                double dot = 0.0;
                for (int k = 0; k < N; ++k)
                    dot += normal[k] * points[k];
                distance[i] = dot - beta;
                anyOut = anyOut || distance[i] > tolerance;
            }
            return anyOut;
        }

        /** signedDistances for n = 1 … kMaxDimension, at n − 1. */
        using SignedDistances = bool (*)(const double *, double, double, const double *, std::size_t, double *);
        constexpr SignedDistances kSignedDistances[] = {signedDistances<1>, signedDistances<2>, signedDistances<3>,
                                                        signedDistances<4>, signedDistances<5>, signedDistances<6>,
                                                        signedDistances<7>, signedDistances<8>};
        static_assert(std::size(kSignedDistances) == Polytope::kMaxDimension, "one kernel per dimension");
    }

    Polytope::Polytope(int dimension, double halfSide)
      : dimension_(dimension), stride_(dimension + (dimension & 1)), halfSide_(halfSide), faceWidth_(dimension), neighbourWidth_(dimension)
    {
        if (dimension < 1 || dimension > kMaxDimension)
            throw std::invalid_argument("chart domains need a manifold dimension between 1 and " +
                                        std::to_string(kMaxDimension));
        const int count = 1 << dimension;
        // Room for the first cuts without reallocation: a chart has about 2n neighbours.
        const std::size_t room = 2 * static_cast<std::size_t>(count);
        points_.reserve(room * stride());
        faces_.reserve(room * static_cast<std::size_t>(dimension));
        faceCount_.reserve(room);
        neighbours_.reserve(room * static_cast<std::size_t>(dimension));
        neighbourCount_.reserve(room);
        blocked_.reserve(room);
        normals_.reserve((2 * static_cast<std::size_t>(dimension) + 2) * stride());
        offsets_.reserve(2 * static_cast<std::size_t>(dimension) + 2);
        points_.assign(static_cast<std::size_t>(count) * stride(), 0.0);
        blocked_.assign(static_cast<std::size_t>(count), 0);
        faceCount_.assign(static_cast<std::size_t>(count), dimension);
        neighbourCount_.assign(static_cast<std::size_t>(count), dimension);
        for (int mask = 0; mask < count; ++mask)
        {
            double *point = points_.data() + static_cast<std::size_t>(mask) * stride();
            for (int i = 0; i < dimension; ++i)
            {
                const bool upper = (mask >> i) & 1;
                point[i] = upper ? halfSide : -halfSide;
                faces_.push_back(2 * i + (upper ? 0 : 1));
                neighbours_.push_back(mask ^ (1 << i));
            }
        }
    }

    std::size_t Polytope::memoryBytes() const
    {
        return points_.capacity() * sizeof(double) + faces_.capacity() * sizeof(int) + faceCount_.capacity() * sizeof(int) +
               neighbours_.capacity() * sizeof(int) + neighbourCount_.capacity() * sizeof(int) + blocked_.capacity() +
               normals_.capacity() * sizeof(double) + offsets_.capacity() * sizeof(double);
    }

    std::vector<std::pair<int, int>> Polytope::edges() const
    {
        std::vector<std::pair<int, int>> found;
        for (std::size_t i = 0; i < vertexCount(); ++i)
        {
            const int *list = neighbours_.data() + i * static_cast<std::size_t>(neighbourWidth_);
            for (int k = 0; k < neighbourCount_[i]; ++k)
                if (list[k] > static_cast<int>(i))
                    found.emplace_back(static_cast<int>(i), list[k]);
        }
        return found;
    }

    bool Polytope::cut(const Eigen::Ref<const Eigen::VectorXd> &a, double beta)
    {
        Workspace workspace;
        return cut(a, beta, workspace);
    }

    bool Polytope::cut(const Eigen::Ref<const Eigen::VectorXd> &a, double beta, Workspace &ws)
    {
        // Relative to the terms of a·v (|a| |v| ≲ |a| r) and, for a small a, to r² (a chart's
        // cuts sit at |a|²/2 with |a| ≤ 2r): an absolute floor would swallow the cuts of charts
        // with r ≲ 1e-5.
        const double tolerance = 1e-10 * std::max(std::min(1.0, halfSide_ * halfSide_), a.norm() * halfSide_);
        const std::size_t count = vertexCount();
        const int n = dimension_;
        ws.distance.resize(count);
        const bool anyOut = kSignedDistances[n - 1](a.data(), beta, tolerance, points_.data(), count, ws.distance.data());
        if (!anyOut)
            return false;  // redundant: most cuts of a well-covered chart are

        if (offsets_.size() >= static_cast<std::size_t>(std::numeric_limits<int>::max() - 2 * kMaxDimension))
            throw std::length_error("a chart domain cannot take more than 2^31 cuts");
        const int face = 2 * dimension_ + static_cast<int>(offsets_.size());
        normals_.resize(normals_.size() + stride(), 0.0);
        Eigen::Map<Eigen::VectorXd>(normals_.data() + normals_.size() - stride(), dimension_) = a;
        offsets_.push_back(beta);
        const std::vector<double> &d = ws.distance;

        // Sides: −1 inside, 0 on the hyperplane (such a vertex joins the new face), 1 outside.
        ws.side.resize(count);
        ws.outside.clear();
        ws.onPlane.clear();
        for (std::size_t i = 0; i < count; ++i)
        {
            const signed char side = d[i] > tolerance ? 1 : (d[i] < -tolerance ? -1 : 0);
            ws.side[i] = side;
            if (side > 0)
                ws.outside.push_back(static_cast<int>(i));
            else if (side == 0)
                ws.onPlane.push_back(static_cast<int>(i));
        }

        // A new vertex on every edge from a vertex cut off to one inside, with the faces the
        // edge's ends share (n − 1 unless degenerate) and the new one. It takes the place of the
        // vertex cut off among the inside one's neighbours, first as ~k (the k-th new vertex),
        // as its own place is not known yet. A vertex on the hyperplane only loses its edge.
        // At most one per edge of a vertex cut off, each with at most faceWidth_ faces.
        std::size_t bound = 0;
        for (const int u : ws.outside)
            bound += static_cast<std::size_t>(neighbourCount_[static_cast<std::size_t>(u)]);
        const std::size_t faceRow = static_cast<std::size_t>(faceWidth_) + 1;
        if (ws.createdPoints.size() < bound * stride())
            ws.createdPoints.resize(bound * stride());
        if (ws.createdFaces.size() < bound * faceRow)
            ws.createdFaces.resize(bound * faceRow);
        ws.createdFaceCount.clear();
        ws.createdNeighbour.clear();
        int widest = faceWidth_;
        for (const int u : ws.outside)
        {
            const auto uu = static_cast<std::size_t>(u);
            for (int k = 0; k < neighbourCount_[uu]; ++k)
            {
                const int w = neighbours_[uu * static_cast<std::size_t>(neighbourWidth_) + static_cast<std::size_t>(k)];
                const auto ww = static_cast<std::size_t>(w);
                if (ws.side[ww] > 0)
                    continue;
                if (ws.side[ww] == 0)
                {
                    removeNeighbour(ww, u);
                    continue;
                }
                const std::size_t at = ws.createdNeighbour.size();
                const double t = d[ww] / (d[ww] - d[uu]), *const in = points_.data() + ww * stride(),
                             *const out = points_.data() + uu * stride();
                double *const created = ws.createdPoints.data() + at * stride();
                for (int i = 0; i < n; ++i)
                    created[i] = in[i] + t * (out[i] - in[i]);
                int *const faces = ws.createdFaces.data() + at * faceRow;
                int *const end = std::set_intersection(facesBegin(ww), facesEnd(ww), facesBegin(uu), facesEnd(uu), faces);
                *end = face;  // face ids grow: the list stays sorted
                const auto faceCount = static_cast<int>(end - faces) + 1;
                ws.createdFaceCount.push_back(faceCount);
                widest = std::max(widest, faceCount);
                replaceNeighbour(ww, u, ~static_cast<int>(at));
                ws.createdNeighbour.push_back(w);
            }
        }

        // The new vertices take the places of those cut off, and then places at the end.
        if (widest > faceWidth_)
            widen(widest, neighbourWidth_);
        const std::size_t created = ws.createdNeighbour.size(), holes = ws.outside.size();
        if (created > holes)
            resizeVertices(count + created - holes);
        ws.onFace.clear();
        for (std::size_t k = 0; k < created; ++k)
        {
            const std::size_t at = k < holes ? static_cast<std::size_t>(ws.outside[k]) : count + (k - holes);
            std::copy(ws.createdPoints.data() + k * stride(), ws.createdPoints.data() + (k + 1) * stride(), points_.data() + at * stride());
            const int *const faces = ws.createdFaces.data() + k * faceRow;
            std::copy(faces, faces + ws.createdFaceCount[k], faces_.data() + at * static_cast<std::size_t>(faceWidth_));
            faceCount_[at] = ws.createdFaceCount[k];
            const int w = ws.createdNeighbour[k];
            neighbours_[at * static_cast<std::size_t>(neighbourWidth_)] = w;
            neighbourCount_[at] = 1;
            blocked_[at] = 0;
            replaceNeighbour(static_cast<std::size_t>(w), ~static_cast<int>(k), static_cast<int>(at));
            if (k < holes)
                ws.side[at] = -1;  // no longer a place to fill
            ws.onFace.push_back(static_cast<int>(at));
        }
        for (const int w : ws.onPlane)
        {
            addFace(static_cast<std::size_t>(w), face);
            ws.onFace.push_back(w);
        }

        // Vertices on the new face are joined when they share n − 1 faces (an edge of the face);
        // two old ones keep the edge they may already have.
        joinOnFace(created, ws);

        // Places still free (more vertices were cut off than created) are filled by the last
        // vertices, in order, and the arrays shrink.
        if (created < holes)
        {
            const std::size_t live = count - (holes - created);
            std::size_t filler = live;
            for (std::size_t k = created; k < holes; ++k)
            {
                const auto hole = static_cast<std::size_t>(ws.outside[k]);
                if (hole >= live)
                    break;
                while (ws.side[filler] > 0)
                    ++filler;
                moveVertex(filler++, hole);
            }
            resizeVertices(live);
        }
        return true;
    }

    void Polytope::resizeVertices(std::size_t count)
    {
        points_.resize(count * stride(), 0.0);
        faces_.resize(count * static_cast<std::size_t>(faceWidth_));
        faceCount_.resize(count);
        neighbours_.resize(count * static_cast<std::size_t>(neighbourWidth_));
        neighbourCount_.resize(count);
        blocked_.resize(count);
    }

    void Polytope::addFace(std::size_t i, int face)
    {
        if (faceCount_[i] == faceWidth_)
            widen(faceWidth_ + 1, neighbourWidth_);
        faces_[i * static_cast<std::size_t>(faceWidth_) + static_cast<std::size_t>(faceCount_[i]++)] = face;
    }

    void Polytope::addNeighbour(std::size_t i, int neighbour)
    {
        if (neighbourCount_[i] == neighbourWidth_)
            widen(faceWidth_, 2 * neighbourWidth_);
        neighbours_[i * static_cast<std::size_t>(neighbourWidth_) + static_cast<std::size_t>(neighbourCount_[i]++)] = neighbour;
    }

    void Polytope::replaceNeighbour(std::size_t i, int from, int to)
    {
        *std::find(neighboursBegin(i), neighboursEnd(i), from) = to;
    }

    void Polytope::removeNeighbour(std::size_t i, int neighbour)
    {
        int *const end = neighboursEnd(i);
        std::copy(std::find(neighboursBegin(i), end, neighbour) + 1, end, std::find(neighboursBegin(i), end, neighbour));
        --neighbourCount_[i];
    }

    void Polytope::widen(int faceWidth, int neighbourWidth)
    {
        const std::size_t count = vertexCount();
        const auto relayout = [count](std::vector<int> &rows, int width, int newWidth) {
            if (newWidth == width)
                return;
            std::vector<int> wider(count * static_cast<std::size_t>(newWidth));
            for (std::size_t i = 0; i < count; ++i)
                std::copy(rows.begin() + static_cast<std::ptrdiff_t>(i * static_cast<std::size_t>(width)),
                          rows.begin() + static_cast<std::ptrdiff_t>((i + 1) * static_cast<std::size_t>(width)),
                          wider.begin() + static_cast<std::ptrdiff_t>(i * static_cast<std::size_t>(newWidth)));
            rows.swap(wider);
        };
        relayout(faces_, faceWidth_, faceWidth);
        relayout(neighbours_, neighbourWidth_, neighbourWidth);
        faceWidth_ = faceWidth;
        neighbourWidth_ = neighbourWidth;
    }

    void Polytope::moveVertex(std::size_t from, std::size_t to)
    {
        std::copy(points_.data() + from * stride(), points_.data() + (from + 1) * stride(), points_.data() + to * stride());
        std::copy(facesBegin(from), facesBegin(from) + faceWidth_, faces_.data() + to * static_cast<std::size_t>(faceWidth_));
        faceCount_[to] = faceCount_[from];
        std::copy(neighboursBegin(from), neighboursEnd(from), neighboursBegin(to));
        neighbourCount_[to] = neighbourCount_[from];
        blocked_[to] = blocked_[from];
        for (const int *k = neighboursBegin(to); k != neighboursEnd(to); ++k)
            replaceNeighbour(static_cast<std::size_t>(*k), static_cast<int>(from), static_cast<int>(to));
    }

    void Polytope::joinOnFace(std::size_t created, Workspace &ws)
    {
        const int n = dimension_;
        const auto m = static_cast<int>(ws.onFace.size());
        // Candidate pairs (positions in onFace, i < j): all of them when there are few; otherwise
        // two vertices with n − 1 common faces share the new face and n − 2 of their other faces,
        // so they share the key of those n − 2.
        ws.pairs.clear();
        bool checked = false;  // every pair is known to span an edge
        if (n <= 2 || m <= kAllPairs)
        {
            for (int i = 0; i < m; ++i)
                for (int j = i + 1; j < m; ++j)
                    ws.pairs.emplace_back(i, j);
        }
        else
        {
            // A key is a 64-bit hash of a set of n − 2 faces: the sum of its faces' hashes, so that
            // a simple vertex's n − 1 keys (each leaving one of its other faces out) are its total
            // minus one term. Equal sets give equal keys; equal keys of two simple vertices are
            // compared as sets (the entry's `pos` keeps the face left out in its low 4 bits), and
            // with a degenerate vertex every pair is checked below (onCommonEdge), so a collision
            // costs a comparison, never an edge. Keys are grouped in an open-addressing table
            // (linear probing, no deletion: all entries of one key lie in the run that starts at
            // its home slot). Its first `slots` entries are in use; those of earlier calls
            // (another stamp) are empty.
            const std::size_t estimate = static_cast<std::size_t>(m) * static_cast<std::size_t>(n);
            std::size_t slots = 64;
            while (slots < 2 * estimate)
                slots *= 2;
            const auto restamp = [&ws](std::size_t size) {
                if (ws.table.size() < size)
                    ws.table.resize(size, {0, -1, 0});
                if (++ws.stamp == 0)  // wrapped: no stale entry may carry the new stamp
                {
                    std::fill(ws.table.begin(), ws.table.end(), Workspace::Slot{0, -1, 0});
                    ws.stamp = 1;
                }
            };
            restamp(slots);
            std::size_t used = 0;
            const int pick = n - 2;
            constexpr int kSubset = 15;  // the low bits of a degenerate vertex's entries
            const auto place = [&](std::size_t mask, const Workspace::Slot &key) {
                std::size_t at = static_cast<std::size_t>(key.key >> 32) & mask;
                const int pos = key.pos >> 4, skip = key.pos & 15;
                for (; ws.table[at].stamp == ws.stamp; at = (at + 1) & mask)
                {
                    const Workspace::Slot &entry = ws.table[at];
                    const int other = entry.pos >> 4, otherSkip = entry.pos & 15;
                    if (entry.key != key.key || other == pos)
                        continue;
                    if (skip != kSubset && otherSkip != kSubset &&
                        !sameFacesBut(facesBegin(static_cast<std::size_t>(ws.onFace[static_cast<std::size_t>(pos)])), skip,
                                      facesBegin(static_cast<std::size_t>(ws.onFace[static_cast<std::size_t>(other)])), otherSkip, pick))
                        continue;
                    ws.pairs.push_back({std::min(pos, other), std::max(pos, other)});
                }
                ws.table[at] = key;
                ws.table[at].stamp = ws.stamp;
            };
            const auto rehash = [&]() {
                // Into a table twice the size (degenerate vertices with many faces).
                ws.rehashed.clear();
                for (std::size_t k = 0; k < slots; ++k)
                    if (ws.table[k].stamp == ws.stamp)
                        ws.rehashed.push_back(ws.table[k]);
                slots *= 2;
                restamp(slots);
                for (Workspace::Slot entry : ws.rehashed)
                {
                    std::size_t at = static_cast<std::size_t>(entry.key >> 32) & (slots - 1);
                    while (ws.table[at].stamp == ws.stamp)
                        at = (at + 1) & (slots - 1);
                    entry.stamp = ws.stamp;
                    ws.table[at] = entry;
                }
            };
            // Only a degenerate vertex can find a pair twice: then the pairs are made unique.
            bool degenerate = false;
            ws.chosen.resize(static_cast<std::size_t>(pick));  // n ≥ 3 here
            std::uint64_t hashes[kMaxHashedFaces];
            for (int pos = 0; pos < m; ++pos)
            {
                const auto vertex = static_cast<std::size_t>(ws.onFace[static_cast<std::size_t>(pos)]);
                const int *faces = facesBegin(vertex);
                const int others = static_cast<int>(facesEnd(vertex) - faces) - 1;  // the last face is the new one
                if (others > kMaxHashedFaces)
                {
                    degenerate = true;
                    for (int q = 0; q < m; ++q)
                        if (q != pos)
                            ws.pairs.emplace_back(std::min(pos, q), std::max(pos, q));
                    continue;
                }
                if (others < pick)
                    continue;
                if (2 * (used + static_cast<std::size_t>(others)) > slots && others == pick + 1)
                    rehash();
                std::uint64_t total = 0;
                for (int k = 0; k < others; ++k)
                    total += hashes[k] = faceHash(faces[k]);
                if (others == pick + 1)  // a simple vertex: leave each of its other faces out
                {
                    for (int k = 0; k < others; ++k)
                        place(slots - 1, Workspace::Slot{total - hashes[k], pos << 4 | k, 0});
                    used += static_cast<std::size_t>(others);
                    continue;
                }
                degenerate = true;
                for (int k = 0; k < pick; ++k)
                    ws.chosen[static_cast<std::size_t>(k)] = k;
                while (true)  // a degenerate vertex: the subsets of `pick` of its other faces, in lexicographic order
                {
                    std::uint64_t key = 0;
                    for (int k = 0; k < pick; ++k)
                        key += hashes[ws.chosen[static_cast<std::size_t>(k)]];
                    if (2 * (used + 1) > slots)
                        rehash();
                    place(slots - 1, Workspace::Slot{key, pos << 4 | kSubset, 0});
                    ++used;
                    int k = pick - 1;
                    while (k >= 0 && ws.chosen[static_cast<std::size_t>(k)] == others - pick + k)
                        --k;
                    if (k < 0)
                        break;
                    ++ws.chosen[static_cast<std::size_t>(k)];
                    for (int l = k + 1; l < pick; ++l)
                        ws.chosen[static_cast<std::size_t>(l)] = ws.chosen[static_cast<std::size_t>(l - 1)] + 1;
                }
            }
            checked = !degenerate;
            if (degenerate)
            {
                std::sort(ws.pairs.begin(), ws.pairs.end());
                ws.pairs.erase(std::unique(ws.pairs.begin(), ws.pairs.end()), ws.pairs.end());
            }
        }

        // Pairs on a common edge are joined. Two old vertices (rarely two or more lie on
        // the hyperplane) keep the edge they may have.
        for (const auto &[i, j] : ws.pairs)
        {
            const int u = ws.onFace[static_cast<std::size_t>(i)], w = ws.onFace[static_cast<std::size_t>(j)];
            const auto uu = static_cast<std::size_t>(u), ww = static_cast<std::size_t>(w);
            if (!checked && !onCommonEdge(uu, ww))
                continue;
            if (static_cast<std::size_t>(i) >= created && std::find(neighboursBegin(uu), neighboursEnd(uu), w) != neighboursEnd(uu))
                continue;
            addNeighbour(uu, w);
            addNeighbour(ww, u);
        }
    }

    bool Polytope::onCommonEdge(std::size_t u, std::size_t w) const
    {
        const int n = dimension_;
        const int common = commonFaces(facesBegin(u), facesEnd(u), facesBegin(w), facesEnd(w));
        if (common < n - 1)
            return false;
        if (common == n - 1 && faceCount_[u] == n && faceCount_[w] == n)
            return true;  // n − 1 of a simple vertex's n faces, which are independent
        // A degenerate vertex may share n − 1 or more faces with another that meet in more than a
        // line (the diagonal of a square face cut along its plane): the rank of their normals
        // decides, by Gaussian elimination with partial pivoting.
        Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, Eigen::Dynamic, kMaxDimension> normals(common, n);
        int row = 0;
        for (const int *i = facesBegin(u), *j = facesBegin(w); i != facesEnd(u) && j != facesEnd(w);)
        {
            if (*i < *j)
                ++i;
            else if (*j < *i)
                ++j;
            else
            {
                if (*i < 2 * n)
                    normals.row(row) = (*i % 2 == 0 ? 1.0 : -1.0) * Eigen::RowVectorXd::Unit(n, *i / 2);
                else
                    normals.row(row) = normal(static_cast<std::size_t>(*i - 2 * n)).transpose().normalized();
                ++row;
                ++i;
                ++j;
            }
        }
        int rank = 0;
        for (int c = 0; c < n && rank < common; ++c)
        {
            int pivot = rank;
            for (int r = rank + 1; r < common; ++r)
                if (std::abs(normals(r, c)) > std::abs(normals(pivot, c)))
                    pivot = r;
            if (std::abs(normals(pivot, c)) <= 1e-9)
                continue;
            normals.row(pivot).swap(normals.row(rank));
            for (int r = rank + 1; r < common; ++r)
                normals.row(r) -= (normals(r, c) / normals(rank, c)) * normals.row(rank);
            ++rank;
        }
        return rank == n - 1;
    }

    bool Polytope::contains(const Eigen::Ref<const Eigen::VectorXd> &s, double tolerance) const
    {
        if (s.lpNorm<Eigen::Infinity>() > halfSide_ + tolerance)
            return false;
        for (std::size_t k = 0; k < offsets_.size(); ++k)
            if (normal(k).dot(s) > offsets_[k] + tolerance)
                return false;
        return true;
    }

    int Polytope::exteriorVertex(double r) const
    {
        const double r2 = r * r * (1.0 + 1e-9);
        const int cubeFaces = 2 * dimension_;
        for (std::size_t i = 0; i < vertexCount(); ++i)
        {
            // A corner of the cube no cut has reached counts as outside: for n ≥ 2 it lies at
            // r√n anyway, for n = 1 the cube [−r, r] is the ball itself and its ends must still
            // be expanded.
            const bool corner = std::all_of(facesBegin(i), facesEnd(i), [&](int f) { return f < cubeFaces; });
            if (!blocked_[i] && (corner || vertex(i).squaredNorm() > r2))
                return static_cast<int>(i);
        }
        return -1;
    }
}
