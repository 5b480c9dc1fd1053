#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <boost/container/small_vector.hpp>

namespace singularis::planners
{
    /** The domain P_i of a chart in its parameter space R^n (Sect. 5.3): the n-cube of half-side
        r circumscribing the ball B_i, cut by the half-spaces s·c ≤ ‖c‖²/2 of neighbouring charts.

        Kept as in the CuikSuite by explicit vertices and edges: a cut classifies the vertices,
        drops those outside, puts a new vertex on every edge that crosses the hyperplane and joins
        two vertices on the hyperplane when they share n − 1 faces (found by hashing the (n − 1)-
        face subsets of each, so a cut costs O(V + E) and not O(V²·E), which in 6-D, with
        thousands of vertices, had been nearly all of the planning time). n is small (at most
        kMaxDimension), so points and face lists live inside the vertices, without heap memory.
        A vertex from which expansion failed can be marked blocked so that it no longer keeps the
        chart open. */
    class Polytope
    {
    public:
        static constexpr int kMaxDimension = 8;
        using Point = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDimension, 1>;

    private:
        struct Vertex
        {
            Point point;
            boost::container::small_vector<int, kMaxDimension> faces;  ///< sorted ids of its faces
            bool blocked = false;
        };
        struct HalfSpace
        {
            Point normal;
            double offset;
        };

    public:
        /** Scratch memory of cut(), reused across calls and polytopes. */
        struct Workspace
        {
            std::vector<double> distance;
            std::vector<int> index;
            std::vector<int> onFace;
            std::vector<Vertex> created;
            std::vector<std::pair<std::uint64_t, int>> table;  ///< (hash of n − 2 faces, position in onFace); -1: empty
            std::vector<std::pair<int, int>> pairs;           ///< candidate edges, positions in onFace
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
            return vertices_.size();
        }
        const Point &vertex(std::size_t i) const
        {
            return vertices_[i].point;
        }
        bool blocked(std::size_t i) const
        {
            return vertices_[i].blocked;
        }
        void block(std::size_t i)
        {
            vertices_[i].blocked = true;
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
        /** Joins the vertices of ws.onFace (the first \e created of them new) that share n − 1
            faces, except old pairs already joined by one of the first \e oldEdges edges. */
        void joinOnFace(std::size_t created, std::size_t oldEdges, Workspace &ws);

        int dimension_ = 0;
        double halfSide_ = 0.0;
        std::vector<Vertex> vertices_;
        std::vector<std::pair<int, int>> edges_;
        std::vector<HalfSpace> cuts_;  ///< face id 2n + k is cuts_[k]
    };
}
