#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace singularis::planners
{
    /** The domain P_i of a chart in its parameter space R^n (Sect. 5.3): the n-cube of half-side
        r circumscribing the ball B_i, cut by the half-spaces s·c ≤ ‖c‖²/2 of neighbouring charts.

        Kept as in the CuikSuite by explicit vertices and edges: a cut classifies the vertices,
        drops those outside, puts a new vertex on every edge that crosses the hyperplane and joins
        two vertices on the hyperplane when they share n − 1 faces (found by hashing the (n − 2)-
        subsets of their other faces, so a cut costs O(V + E) and not O(V²·E), which in 6-D, with
        thousands of vertices, had been nearly all of the planning time). n is small (at most
        kMaxDimension). The vertices' coordinates and face lists are kept in flat arrays, a few
        hundred bytes for a planar chart, so that an atlas of thousands of charts touches little
        memory. A vertex from which expansion failed can be marked blocked so that it no longer
        keeps the chart open. */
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
            std::vector<int> index;         ///< new number of a kept vertex, -1: dropped
            std::vector<int> onPlane;       ///< new numbers of the old vertices on the hyperplane
            std::vector<int> onFace;
            std::vector<double> createdPoints;  ///< the new vertices, stride() apart
            std::vector<int> createdFaces;      ///< their faces, one list after another
            std::vector<int> createdFaceEnd;    ///< where each list ends in createdFaces
            std::vector<int> faces;             ///< the old face lists, when they cannot grow in place
            struct Slot
            {
                std::uint64_t low, high;  ///< n − 2 faces of a vertex, packed
                int pos;                  ///< of the vertex in onFace
                unsigned stamp;           ///< the call that filled it
            };
            std::vector<Slot> table;
            std::vector<Slot> rehashed;
            unsigned stamp = 0;
            std::vector<std::pair<int, int>> pairs;        ///< candidate edges, positions in onFace
            std::vector<std::pair<int, int>> sortedPairs;
            std::vector<int> bucket;
            std::vector<std::pair<int, int>> faceEdges;       ///< old edges between old vertices on the face
            std::vector<int> chosen;
            std::vector<char> oldOnFace;  ///< per vertex: an old vertex on the new face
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
        const std::vector<std::pair<int, int>> &edges() const
        {
            return edges_;
        }

        /** Intersects with {s : a·s ≤ β}; returns true when some vertex was cut off. */
        bool cut(const Eigen::Ref<const Eigen::VectorXd> &a, double beta, Workspace &workspace);
        bool cut(const Eigen::Ref<const Eigen::VectorXd> &a, double beta);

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
            return faces_.data() + faceBegin_[i];
        }
        const int *facesEnd(std::size_t i) const
        {
            return faces_.data() + faceBegin_[i + 1];
        }

        /** Joins the vertices of ws.onFace (the first \e created of them new) that share n − 1
            faces, except old pairs already joined by one of the first \e oldEdges edges. */
        void joinOnFace(std::size_t created, std::size_t oldEdges, Workspace &ws);

        int dimension_ = 0;
        int stride_ = 0;
        double halfSide_ = 0.0;
        std::vector<double> points_;      ///< the vertices, stride() doubles apart
        std::vector<int> faces_;          ///< sorted ids of the faces of each vertex, one list after another
        std::vector<int> faceBegin_;      ///< vertex i's faces are faces_[faceBegin_[i], faceBegin_[i + 1])
        std::vector<char> blocked_;       ///< per vertex
        std::vector<std::pair<int, int>> edges_;
        std::vector<double> normals_;     ///< face id 2n + k is {s : normal(k)·s ≤ offsets_[k]}
        std::vector<double> offsets_;
    };
}
