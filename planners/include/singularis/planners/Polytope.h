#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace singularis::planners
{
    /** The domain P_i of a chart in its parameter space R^n (Sect. 5.3): the n-cube of half-side
        r circumscribing the ball B_i, cut by the half-spaces s·c ≤ ‖c‖²/2 of neighbouring charts.

        Kept as in the CuikSuite by explicit vertices, each with its faces and its neighbours
        along the edges. A cut finds the vertices outside with one pass of dot products, and then
        works only where the polytope changes: a new vertex on every edge from a vertex cut off to
        one kept, taking its place in the kept vertex's neighbours; joins two vertices on the
        hyperplane when they share n − 1 independent faces (found by hashing the (n − 2)-subsets of
        their other faces). The new vertices take the places of those cut off, and the last vertices fill any
        places left, so that the vertices stay numbered 0 to V − 1. So a cut costs
        O(V·n) for the dot products plus the size of the change, not O(V + E) passes over the whole
        polytope, which in 6-D, with a thousand vertices and a hundred changed per cut, had been
        most of the planning time. n is small (at most kMaxDimension). Faces and neighbours are
        kept in flat arrays, n per vertex for a simple polytope and more, for every vertex, once
        a degenerate one needs them. A vertex from which expansion failed can be marked blocked
        so that it no longer keeps the chart open. */
    class Polytope
    {
    public:
        static constexpr int kMaxDimension = 8;
        /** A vertex, viewed in place (valid until the next cut). */
        using Point = Eigen::Map<const Eigen::VectorXd, Eigen::Aligned16>;

        /** Scratch memory of cut(), reused across calls and polytopes. */
        struct Workspace
        {
            std::vector<double> distance;
            std::vector<signed char> side;  ///< −1 inside, 0 on the hyperplane, 1 outside
            std::vector<int> outside;       ///< the vertices cut off, in increasing order
            std::vector<int> onPlane;       ///< the old vertices on the hyperplane
            std::vector<int> onFace;        ///< the vertices of the new face: the new ones, then onPlane
            std::vector<double> createdPoints;  ///< the new vertices, stride() apart
            std::vector<int> createdFaces;      ///< their faces, one row of faceWidth_ + 1 each
            std::vector<int> createdFaceCount;
            std::vector<int> createdNeighbour;  ///< the inside end of each one's edge
            struct Slot
            {
                std::uint64_t key;  ///< of n − 2 faces of a vertex
                int pos;            ///< 16 × the vertex's place in onFace + the face left out (15: several)
                unsigned stamp;     ///< the call that filled it
            };
            std::vector<Slot> table;
            std::vector<Slot> rehashed;
            unsigned stamp = 0;
            std::vector<std::pair<int, int>> pairs;        ///< candidate edges, positions in onFace
            std::vector<int> chosen;
        };

        Polytope() = default;
        /** The cube [−h, h]^n; throws std::invalid_argument unless 1 ≤ n ≤ kMaxDimension. */
        Polytope(int dimension, double halfSide);

        int dimension() const
        {
            return dimension_;
        }
        std::size_t vertexCount() const
        {
            return blocked_.size();
        }
        Point vertex(std::size_t i) const
        {
            return Point(points_.data() + i * static_cast<std::size_t>(stride_), dimension_);
        }
        bool blocked(std::size_t i) const
        {
            return blocked_[i] != 0;
        }
        void block(std::size_t i)
        {
            blocked_[i] = 1;
        }
        /** The edges (u, w), u < w, in the order of u and then of w's place among u's neighbours. */
        std::vector<std::pair<int, int>> edges() const;

        /** Intersects with {s : a·s ≤ β}; returns true when some vertex was cut off. */
        bool cut(const Eigen::Ref<const Eigen::VectorXd> &a, double beta, Workspace &workspace);
        bool cut(const Eigen::Ref<const Eigen::VectorXd> &a, double beta);

        /** Bytes held by the vertices, their faces and neighbours, and the cuts (capacities). */
        std::size_t memoryBytes() const;

        /** s satisfies every cut and the cube, with `tolerance`. */
        bool contains(const Eigen::Ref<const Eigen::VectorXd> &s, double tolerance = 1e-9) const;

        /** Index of a vertex outside the ball of radius r that is not blocked (the first found,
            so that expansion is deterministic), or -1: the chart is closed (Sect. 5.3). A corner
            of the cube that no cut has reached counts as outside, also for n = 1, where the
            cube's ends lie on the ball. */
        int exteriorVertex(double r) const;

    private:
        /** Doubles from one vertex (or cut normal) to the next: n rounded up to even, so that every
            point is 16-byte aligned. */
        std::size_t stride() const
        {
            return static_cast<std::size_t>(stride_);
        }
        Point normal(std::size_t k) const
        {
            return Point(normals_.data() + k * stride(), dimension_);
        }
        const int *facesBegin(std::size_t i) const
        {
            return faces_.data() + i * static_cast<std::size_t>(faceWidth_);
        }
        const int *facesEnd(std::size_t i) const
        {
            return facesBegin(i) + faceCount_[i];
        }
        int *neighboursBegin(std::size_t i)
        {
            return neighbours_.data() + i * static_cast<std::size_t>(neighbourWidth_);
        }
        int *neighboursEnd(std::size_t i)
        {
            return neighboursBegin(i) + neighbourCount_[i];
        }

        /** Room for `count` vertices (the first ones kept). */
        void resizeVertices(std::size_t count);
        /** Adds face ids to vertex i's list and neighbours to its neighbours, widening the rows
            of every vertex when it has no room (a degenerate vertex). */
        void addFace(std::size_t i, int face);
        void addNeighbour(std::size_t i, int neighbour);
        void replaceNeighbour(std::size_t i, int from, int to);
        void removeNeighbour(std::size_t i, int neighbour);
        void widen(int faceWidth, int neighbourWidth);
        /** Moves vertex \e from to the place \e to (whose vertex was cut off), renaming it in its
            neighbours' lists. */
        void moveVertex(std::size_t from, std::size_t to);

        /** Vertices u and w span an edge: they share n − 1 independent faces. */
        bool onCommonEdge(std::size_t u, std::size_t w) const;
        /** Joins the vertices of ws.onFace (the first \e created of them new) that span an edge,
            except old pairs already neighbours. */
        void joinOnFace(std::size_t created, Workspace &ws);

        int dimension_ = 0;
        int stride_ = 0;
        double halfSide_ = 0.0;
        int faceWidth_ = 0;               ///< room for faces per vertex
        int neighbourWidth_ = 0;          ///< room for neighbours per vertex
        std::vector<double> points_;      ///< the vertices, stride() doubles apart
        std::vector<int> faces_;          ///< sorted ids of the faces of each vertex, faceWidth_ apart
        std::vector<int> faceCount_;      ///< per vertex
        std::vector<int> neighbours_;     ///< the neighbours of each vertex, neighbourWidth_ apart
        std::vector<int> neighbourCount_; ///< per vertex
        std::vector<char> blocked_;       ///< per vertex
        std::vector<double> normals_;     ///< face id 2n + k is {s : normal(k)·s ≤ offsets_[k]}
        std::vector<double> offsets_;
    };
}
