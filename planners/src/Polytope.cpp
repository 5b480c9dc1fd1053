#include "singularis/planners/Polytope.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace singularis::planners
{
    namespace
    {
        template <typename A, typename B>
        int commonFaces(const A &a, const B &b)
        {
            int count = 0;
            for (auto i = a.begin(), j = b.begin(); i != a.end() && j != b.end();)
            {
                if (*i < *j)
                    ++i;
                else if (*j < *i)
                    ++j;
                else
                {
                    ++count;
                    ++i;
                    ++j;
                }
            }
            return count;
        }
    }

    Polytope::Polytope(int dimension, double halfSide) : dimension_(dimension), halfSide_(halfSide)
    {
        if (dimension < 1 || dimension > kMaxDimension)
            throw std::invalid_argument("chart domains need a manifold dimension between 1 and " +
                                        std::to_string(kMaxDimension));
        const int count = 1 << dimension;
        vertices_.resize(count);
        for (int mask = 0; mask < count; ++mask)
        {
            Vertex &v = vertices_[mask];
            v.point.resize(dimension);
            for (int i = 0; i < dimension; ++i)
            {
                const bool upper = (mask >> i) & 1;
                v.point[i] = upper ? halfSide : -halfSide;
                v.faces.push_back(2 * i + (upper ? 0 : 1));
            }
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
        const std::size_t count = vertices_.size();
        ws.distance.resize(count);
        bool anyOut = false;
        for (std::size_t i = 0; i < count; ++i)
        {
            ws.distance[i] = a.dot(vertices_[i].point) - beta;
            anyOut = anyOut || ws.distance[i] > tolerance;
        }
        if (!anyOut)
            return false;  // redundant: most cuts of a well-covered chart are

        const int face = 2 * dimension_ + static_cast<int>(cuts_.size());
        cuts_.push_back({a, beta});
        const std::vector<double> &d = ws.distance;

        // New vertices where edges cross the hyperplane, with the kept end of their edge.
        ws.created.clear();
        ws.onFace.clear();  // first: the kept end of each created vertex's edge
        for (const auto &[u, w] : edges_)
        {
            const bool uIn = d[u] < -tolerance, wIn = d[w] < -tolerance;
            if (!((uIn && d[w] > tolerance) || (wIn && d[u] > tolerance)))
                continue;
            const int in = uIn ? u : w, out = uIn ? w : u;
            Vertex v;
            v.point = vertices_[in].point + (d[in] / (d[in] - d[out])) * (vertices_[out].point - vertices_[in].point);
            std::set_intersection(vertices_[in].faces.begin(), vertices_[in].faces.end(), vertices_[out].faces.begin(),
                                  vertices_[out].faces.end(), std::back_inserter(v.faces));
            v.faces.push_back(face);  // face ids grow: the list stays sorted
            ws.created.push_back(std::move(v));
            ws.onFace.push_back(in);
        }

        // Drop the vertices outside, renumbering in place; the created ones follow.
        ws.index.assign(count, -1);
        std::size_t kept = 0;
        for (std::size_t i = 0; i < count; ++i)
        {
            if (d[i] > tolerance)
                continue;
            ws.index[i] = static_cast<int>(kept);
            if (kept != i)
                vertices_[kept] = std::move(vertices_[i]);
            ++kept;
        }
        vertices_.resize(kept);
        std::size_t keptEdges = 0;
        for (const auto &[u, w] : edges_)
            if (ws.index[u] >= 0 && ws.index[w] >= 0)
                edges_[keptEdges++] = {ws.index[u], ws.index[w]};
        edges_.resize(keptEdges);
        const std::size_t oldEdges = keptEdges;
        for (std::size_t k = 0; k < ws.created.size(); ++k)
        {
            edges_.emplace_back(ws.index[ws.onFace[k]], static_cast<int>(vertices_.size()));
            ws.onFace[k] = static_cast<int>(vertices_.size());
            vertices_.push_back(std::move(ws.created[k]));
        }
        // Old vertices on the hyperplane join the new face.
        const std::size_t created = ws.onFace.size();
        for (std::size_t i = 0; i < count; ++i)
            if (ws.index[i] >= 0 && d[i] >= -tolerance)
            {
                vertices_[ws.index[i]].faces.push_back(face);
                ws.onFace.push_back(ws.index[i]);
            }

        // Vertices on the new face are joined when they share n − 1 faces (an edge of the face);
        // two old ones keep the edge they may already have.
        for (std::size_t i = 0; i < ws.onFace.size(); ++i)
            for (std::size_t j = i + 1; j < ws.onFace.size(); ++j)
            {
                const int u = ws.onFace[i], w = ws.onFace[j];
                if (commonFaces(vertices_[u].faces, vertices_[w].faces) < dimension_ - 1)
                    continue;
                const bool known = i >= created && std::any_of(edges_.begin(), edges_.begin() + oldEdges, [&](const auto &e) {
                                       return (e.first == u && e.second == w) || (e.first == w && e.second == u);
                                   });
                if (!known)
                    edges_.emplace_back(u, w);
            }
        return true;
    }

    bool Polytope::contains(const Eigen::Ref<const Eigen::VectorXd> &s, double tolerance) const
    {
        if (s.lpNorm<Eigen::Infinity>() > halfSide_ + tolerance)
            return false;
        for (const HalfSpace &h : cuts_)
            if (h.normal.dot(s) > h.offset + tolerance)
                return false;
        return true;
    }

    int Polytope::exteriorVertex(double r) const
    {
        const double r2 = r * r * (1.0 + 1e-9);
        const int cubeFaces = 2 * dimension_;
        for (std::size_t i = 0; i < vertices_.size(); ++i)
        {
            const Vertex &v = vertices_[i];
            // A corner of the cube no cut has reached counts as outside: for n ≥ 2 it lies at
            // r√n anyway, for n = 1 the cube [−r, r] is the ball itself and its ends must still
            // be expanded.
            const bool corner = std::all_of(v.faces.begin(), v.faces.end(), [&](int f) { return f < cubeFaces; });
            if (!v.blocked && (corner || v.point.squaredNorm() > r2))
                return static_cast<int>(i);
        }
        return -1;
    }
}
