#include "singularis/planners/Polytope.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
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

        /** A vertex's faces other than the new one, up to kMaxDimension − 1 of them, packed into one
            128-bit key (a GCC and Clang extension), kFaceBits per face id (the ids stay below
            2^kFaceBits, checked by cut()). */
        using Key = unsigned __int128;
        constexpr int kFaceBits = 18;
        static_assert((Polytope::kMaxDimension - 1) * kFaceBits <= 128, "n - 1 faces fit in a key");

        /** Beyond this many faces a (degenerate) vertex is compared with every other one instead of
            hashing its C(faces − 1, n − 2) subsets. */
        constexpr int kMaxHashedFaces = 12;

        /** Up to this many vertices on the new face every pair is tested directly. */
        constexpr int kAllPairs = 16;
    }

    Polytope::Polytope(int dimension, double halfSide)
      : dimension_(dimension), stride_(dimension + (dimension & 1)), halfSide_(halfSide)
    {
        if (dimension < 1 || dimension > kMaxDimension)
            throw std::invalid_argument("chart domains need a manifold dimension between 1 and " +
                                        std::to_string(kMaxDimension));
        const int count = 1 << dimension;
        // Room for the first cuts without reallocation: a chart has about 2n neighbours.
        const std::size_t room = 2 * static_cast<std::size_t>(count);
        points_.reserve(room * stride());
        faces_.reserve(room * static_cast<std::size_t>(dimension + 1));
        faceBegin_.reserve(room + 1);
        blocked_.reserve(room);
        edges_.reserve(2 * static_cast<std::size_t>(count * dimension / 2));
        normals_.reserve((2 * static_cast<std::size_t>(dimension) + 2) * stride());
        offsets_.reserve(2 * static_cast<std::size_t>(dimension) + 2);
        points_.assign(static_cast<std::size_t>(count) * stride(), 0.0);
        blocked_.assign(static_cast<std::size_t>(count), 0);
        faceBegin_.push_back(0);
        for (int mask = 0; mask < count; ++mask)
        {
            double *point = points_.data() + static_cast<std::size_t>(mask) * stride();
            for (int i = 0; i < dimension; ++i)
            {
                const bool upper = (mask >> i) & 1;
                point[i] = upper ? halfSide : -halfSide;
                faces_.push_back(2 * i + (upper ? 0 : 1));
            }
            faceBegin_.push_back(static_cast<int>(faces_.size()));
            for (int i = 0; i < dimension; ++i)
                if (!((mask >> i) & 1))
                    edges_.emplace_back(mask, mask | (1 << i));
        }
    }

    bool Polytope::cut(const Eigen::Ref<const Eigen::VectorXd> &a, double beta)
    {
        Workspace workspace;
        return cut(a, beta, workspace);
    }

    bool Polytope::cut(const Eigen::Ref<const Eigen::VectorXd> &a, double beta, Workspace &ws)
    {
        const double tolerance = 1e-10 * std::max(1.0, a.norm() * halfSide_);
        const std::size_t count = vertexCount(), step = stride();
        ws.distance.resize(count);
        bool anyOut = false;
        for (std::size_t i = 0; i < count; ++i)
        {
            ws.distance[i] = a.dot(vertex(i)) - beta;
            anyOut = anyOut || ws.distance[i] > tolerance;
        }
        if (!anyOut)
            return false;  // redundant: most cuts of a well-covered chart are

        const int face = 2 * dimension_ + static_cast<int>(offsets_.size());
        if (face >= (1 << kFaceBits))
            throw std::length_error("a chart domain cannot take more than 2^18 cuts");
        normals_.resize(normals_.size() + step, 0.0);
        Eigen::Map<Eigen::VectorXd>(normals_.data() + normals_.size() - step, dimension_) = a;
        offsets_.push_back(beta);
        const std::vector<double> &d = ws.distance;

        // Sides (−1 inside, 0 on the hyperplane, 1 outside) and the new numbers of the kept
        // vertices, in their order (-1: dropped).
        // Old vertices on the hyperplane join the new face: their lists grow by one, in place
        // unless one would grow into the list of the next vertex before enough lists were dropped.
        ws.side.resize(count);
        ws.index.resize(count);
        ws.onPlane.clear();
        int kept = 0;
        bool inPlace = true;
        std::ptrdiff_t growth = 0;
        for (std::size_t i = 0; i < count; ++i)
        {
            const signed char side = d[i] > tolerance ? 1 : (d[i] < -tolerance ? -1 : 0);
            ws.side[i] = side;
            ws.index[i] = side > 0 ? -1 : kept++;
            if (side > 0)
                growth -= faceBegin_[i + 1] - faceBegin_[i];
            else if (side == 0)
            {
                ws.onPlane.push_back(ws.index[i]);
                inPlace = inPlace && growth < 0;
                ++growth;
            }
        }

        // One pass over the edges: a kept one is renumbered in place; one that crosses the
        // hyperplane gives a new vertex, with (in onFace) the new number of its kept end.
        ws.createdPoints.clear();
        ws.createdFaces.clear();
        ws.createdFaceEnd.clear();
        ws.onFace.clear();
        std::size_t keptEdges = 0;
        for (std::size_t e = 0; e < edges_.size(); ++e)
        {
            const auto [u, w] = edges_[e];
            const int su = ws.side[static_cast<std::size_t>(u)], sw = ws.side[static_cast<std::size_t>(w)];
            if (su <= 0 && sw <= 0)
            {
                edges_[keptEdges++] = {ws.index[static_cast<std::size_t>(u)], ws.index[static_cast<std::size_t>(w)]};
                continue;
            }
            if (su * sw != -1)
                continue;
            const int in = su < 0 ? u : w, out = su < 0 ? w : u;
            ws.createdPoints.resize(ws.createdPoints.size() + step, 0.0);
            Eigen::Map<Eigen::VectorXd>(ws.createdPoints.data() + ws.createdPoints.size() - step, dimension_) =
                vertex(in) + (d[in] / (d[in] - d[out])) * (vertex(out) - vertex(in));
            // The faces the edge's ends share (n − 1 unless degenerate), and the new one.
            std::set_intersection(facesBegin(in), facesEnd(in), facesBegin(out), facesEnd(out),
                                  std::back_inserter(ws.createdFaces));
            ws.createdFaces.push_back(face);  // face ids grow: the list stays sorted
            ws.createdFaceEnd.push_back(static_cast<int>(ws.createdFaces.size()));
            ws.onFace.push_back(ws.index[static_cast<std::size_t>(in)]);
        }
        edges_.resize(keptEdges);
        const std::size_t oldEdges = keptEdges;

        // Drop the vertices outside, moving the kept ones down; the created ones follow.
        const int *source = faces_.data();
        if (!inPlace)
        {
            ws.faces.assign(faces_.begin(), faces_.end());
            faces_.resize(faces_.size() + ws.onPlane.size());
            source = ws.faces.data();
        }
        // Runs of kept vertices move with one copy each; a run ends after a vertex on the
        // hyperplane, whose list gains the new face. faceBegin_ is rewritten behind its reads.
        int write = 0, begin = faceBegin_[0];
        for (std::size_t i = 0; i < count;)
        {
            if (ws.side[i] > 0)
            {
                begin = faceBegin_[++i];
                continue;
            }
            std::size_t j = i;
            bool onPlane = false;
            while (j < count && ws.side[j] <= 0 && !onPlane)
                onPlane = ws.side[j++] == 0;
            const auto moved = static_cast<std::size_t>(ws.index[i]);  // the run's new place
            if (moved != i)
            {
                std::copy(points_.data() + i * step, points_.data() + j * step, points_.data() + moved * step);
                std::copy(blocked_.begin() + static_cast<std::ptrdiff_t>(i), blocked_.begin() + static_cast<std::ptrdiff_t>(j),
                          blocked_.begin() + static_cast<std::ptrdiff_t>(moved));
            }
            const int end = faceBegin_[j];
            if (write != begin || !inPlace)
                std::copy(source + begin, source + end, faces_.data() + write);  // forward: write < begin
            const int shift = write - begin;
            for (std::size_t k = i; k < j; ++k)
                faceBegin_[moved + (k - i) + 1] = faceBegin_[k + 1] + shift;
            write = end + shift;
            if (onPlane)
                faces_[static_cast<std::size_t>(write++)] = face;
            faceBegin_[moved + (j - i)] = write;
            begin = end;
            i = j;
        }
        const std::size_t created = ws.onFace.size(), keptCount = static_cast<std::size_t>(kept);
        points_.resize(keptCount * step);
        points_.insert(points_.end(), ws.createdPoints.begin(), ws.createdPoints.end());
        blocked_.resize(keptCount);
        blocked_.resize(keptCount + created, 0);
        for (std::size_t k = 0; k < created; ++k)
        {
            edges_.emplace_back(ws.onFace[k], static_cast<int>(keptCount + k));
            ws.onFace[k] = static_cast<int>(keptCount + k);
        }
        faces_.resize(static_cast<std::size_t>(write));
        faces_.insert(faces_.end(), ws.createdFaces.begin(), ws.createdFaces.end());
        faceBegin_.resize(keptCount + 1);
        for (const int createdEnd : ws.createdFaceEnd)
            faceBegin_.push_back(write + createdEnd);
        ws.onFace.insert(ws.onFace.end(), ws.onPlane.begin(), ws.onPlane.end());

        // Vertices on the new face are joined when they share n − 1 faces (an edge of the face);
        // two old ones keep the edge they may already have.
        joinOnFace(created, oldEdges, ws);
        return true;
    }

    void Polytope::joinOnFace(std::size_t created, std::size_t oldEdges, Workspace &ws)
    {
        const int n = dimension_;
        const auto m = static_cast<int>(ws.onFace.size());
        // Candidate pairs (positions in onFace, i < j): all of them when there are few; otherwise
        // two vertices with n − 1 common faces share the new face and n − 2 of their other faces,
        // so they share the key of those n − 2.
        ws.pairs.clear();
        bool checked = false;  // every pair is known to have n − 1 common faces
        if (n <= 2 || m <= kAllPairs)
        {
            for (int i = 0; i < m; ++i)
                for (int j = i + 1; j < m; ++j)
                    ws.pairs.emplace_back(i, j);
        }
        else
        {
            // A key is the sorted list of n − 2 faces, packed: equal keys are equal lists, so a
            // match needs no check. Keys are grouped in an open-addressing table (linear probing,
            // no deletion: all entries of one key lie in the run that starts at its home slot). Its
            // first `slots` entries are in use; those of earlier calls (another stamp) are empty.
            const std::size_t estimate = static_cast<std::size_t>(m) * static_cast<std::size_t>(n);
            std::size_t slots = 64;
            while (slots < 2 * estimate)
                slots *= 2;
            const auto restamp = [&ws](std::size_t size) {
                if (ws.table.size() < size)
                    ws.table.resize(size, {0, 0, -1, 0});
                if (++ws.stamp == 0)  // wrapped: no stale entry may carry the new stamp
                {
                    std::fill(ws.table.begin(), ws.table.end(), Workspace::Slot{0, 0, -1, 0});
                    ws.stamp = 1;
                }
            };
            restamp(slots);
            std::size_t used = 0;
            checked = true;
            const int pick = n - 2;
            const auto home = [](const Workspace::Slot &key, std::size_t mask) {
                std::uint64_t z = key.low ^ (key.high * 0x9e3779b97f4a7c15ULL);
                z = (z ^ (z >> 29)) * 0xbf58476d1ce4e5b9ULL;
                return static_cast<std::size_t>(z ^ (z >> 32)) & mask;
            };
            const auto place = [&](std::size_t mask, const Workspace::Slot &key) {
                std::size_t at = home(key, mask);
                for (; ws.table[at].stamp == ws.stamp; at = (at + 1) & mask)
                {
                    const Workspace::Slot &entry = ws.table[at];
                    if (entry.low == key.low && entry.high == key.high && entry.pos != key.pos)
                        ws.pairs.push_back({std::min(key.pos, entry.pos), std::max(key.pos, entry.pos)});
                }
                ws.table[at] = key;
                ws.table[at].stamp = ws.stamp;
            };
            const auto insert = [&](const Workspace::Slot &key) {
                if (2 * (used + 1) > slots)
                {
                    // Rehash into a table twice the size (degenerate vertices with many faces).
                    ws.rehashed.clear();
                    for (std::size_t k = 0; k < slots; ++k)
                        if (ws.table[k].stamp == ws.stamp)
                            ws.rehashed.push_back(ws.table[k]);
                    slots *= 2;
                    restamp(slots);
                    for (Workspace::Slot entry : ws.rehashed)
                    {
                        std::size_t at = home(entry, slots - 1);
                        while (ws.table[at].stamp == ws.stamp)
                            at = (at + 1) & (slots - 1);
                        entry.stamp = ws.stamp;
                        ws.table[at] = entry;
                    }
                }
                place(slots - 1, key);
                ++used;
            };
            // A list of faces, packed: kFaceBits each, the first lowest.
            const auto packed = [](const int *faces, int count) {
                Key key = 0;
                for (int k = count - 1; k >= 0; --k)
                    key = (key << kFaceBits) | static_cast<Key>(faces[k]);
                return key;
            };
            const auto slot = [](Key key, int pos) {
                return Workspace::Slot{static_cast<std::uint64_t>(key), static_cast<std::uint64_t>(key >> 64), pos, 0};
            };
            // Each pair is found when its second vertex is inserted: the pairs come sorted by
            // their second position, and a stable counting sort by the first sorts them (unless
            // a degenerate vertex added all its pairs at once).
            bool sortedBySecond = true;
            ws.chosen.resize(static_cast<std::size_t>(pick));  // n ≥ 3 here
            for (int pos = 0; pos < m; ++pos)
            {
                const auto vertex = static_cast<std::size_t>(ws.onFace[static_cast<std::size_t>(pos)]);
                const int *faces = facesBegin(vertex);
                const int others = static_cast<int>(facesEnd(vertex) - faces) - 1;  // the last face is the new one
                if (others > kMaxHashedFaces)
                {
                    sortedBySecond = false;
                    checked = false;
                    for (int q = 0; q < m; ++q)
                        if (q != pos)
                            ws.pairs.emplace_back(std::min(pos, q), std::max(pos, q));
                    continue;
                }
                if (others < pick)
                    continue;
                if (others == pick + 1)  // a simple vertex: leave each of its other faces out
                {
                    const Key all = packed(faces, others);
                    for (int k = 0; k < others; ++k)
                    {
                        const Key below = all & ((Key(1) << (kFaceBits * k)) - 1);
                        insert(slot(below | ((all >> (kFaceBits * (k + 1))) << (kFaceBits * k)), pos));
                    }
                    continue;
                }
                for (int k = 0; k < pick; ++k)
                    ws.chosen[static_cast<std::size_t>(k)] = k;
                while (true)  // a degenerate vertex: the subsets of `pick` of its other faces, in lexicographic order
                {
                    Key key = 0;
                    for (int k = pick - 1; k >= 0; --k)
                        key = (key << kFaceBits) | static_cast<Key>(faces[ws.chosen[static_cast<std::size_t>(k)]]);
                    insert(slot(key, pos));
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
            if (sortedBySecond)
            {
                ws.bucket.assign(static_cast<std::size_t>(m) + 1, 0);
                for (const auto &pair : ws.pairs)
                    ++ws.bucket[static_cast<std::size_t>(pair.first) + 1];
                for (int i = 0; i < m; ++i)
                    ws.bucket[static_cast<std::size_t>(i) + 1] += ws.bucket[static_cast<std::size_t>(i)];
                ws.sortedPairs.resize(ws.pairs.size());
                for (const auto &pair : ws.pairs)
                    ws.sortedPairs[static_cast<std::size_t>(ws.bucket[static_cast<std::size_t>(pair.first)]++)] = pair;
                ws.pairs.swap(ws.sortedPairs);
            }
            else
                std::sort(ws.pairs.begin(), ws.pairs.end());
            ws.pairs.erase(std::unique(ws.pairs.begin(), ws.pairs.end()), ws.pairs.end());
        }

        // The old edges between old vertices on the face (rarely two or more lie on it), to keep
        // an edge from being doubled.
        ws.faceEdges.clear();
        if (ws.onFace.size() >= created + 2)
        {
            ws.oldOnFace.assign(vertexCount(), 0);
            for (std::size_t i = created; i < ws.onFace.size(); ++i)
                ws.oldOnFace[static_cast<std::size_t>(ws.onFace[i])] = 1;
            for (std::size_t e = 0; e < oldEdges; ++e)
            {
                const auto [u, w] = edges_[e];
                if (ws.oldOnFace[static_cast<std::size_t>(u)] && ws.oldOnFace[static_cast<std::size_t>(w)])
                    ws.faceEdges.emplace_back(std::min(u, w), std::max(u, w));
            }
            std::sort(ws.faceEdges.begin(), ws.faceEdges.end());
        }

        // In the order of the pairs (i < j), as a double loop over onFace would add them; written
        // in place after one resize, as emplace_back in this loop was not inlined.
        std::size_t edgeCount = edges_.size();
        edges_.resize(edgeCount + ws.pairs.size());
        for (const auto &[i, j] : ws.pairs)
        {
            const int u = ws.onFace[static_cast<std::size_t>(i)], w = ws.onFace[static_cast<std::size_t>(j)];
            const auto uu = static_cast<std::size_t>(u), ww = static_cast<std::size_t>(w);
            if (!checked && commonFaces(facesBegin(uu), facesEnd(uu), facesBegin(ww), facesEnd(ww)) < n - 1)
                continue;
            const bool known = static_cast<std::size_t>(i) >= created &&
                               std::binary_search(ws.faceEdges.begin(), ws.faceEdges.end(), std::make_pair(std::min(u, w), std::max(u, w)));
            edges_[edgeCount] = {u, w};
            edgeCount += !known;
        }
        edges_.resize(edgeCount);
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
