#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace singularis::mechanisms
{
    /** A surface as triangles, for the `mesh` shape of the geometry section. */
    struct TriangleMesh
    {
        std::vector<Eigen::Vector3d> vertices;
        std::vector<Eigen::Vector3i> triangles;  ///< vertex indices, counter-clockwise seen from outside
    };

    /** Reads every mesh of a file in any format Assimp imports (STL, OBJ, PLY, COLLADA, ...):
        polygons triangulated, node transforms applied, points and lines dropped, each coordinate
        multiplied by `scale`. Throws std::runtime_error with Assimp's reason when the file cannot
        be read or holds no triangle. */
    TriangleMesh loadTriangleMesh(const std::string &path, const Eigen::Vector3d &scale);
}
