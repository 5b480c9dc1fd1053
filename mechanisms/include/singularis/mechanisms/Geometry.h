#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "singularis/mechanisms/MechanismFile.h"
#include "singularis/mechanisms/TriangleMesh.h"

namespace singularis::mechanisms
{
    /** A solid primitive with its pose in a frame (a link frame, or F_1 for an obstacle).

        Box: `size` holds the three full sides; cylinder and capsule: `radius` and `length` along
        the local z axis, centred; sphere: `radius`; mesh: the triangles of a file, scaled. */
    struct Shape
    {
        enum class Type
        {
            Box,
            Cylinder,
            Capsule,
            Sphere,
            Mesh
        };
        Type type = Type::Box;
        Eigen::Vector3d size = Eigen::Vector3d::Zero();
        double radius = 0.0;
        double length = 0.0;
        std::shared_ptr<const TriangleMesh> mesh;  ///< Mesh only, in the shape frame
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    };

    struct Obstacle
    {
        std::string name;
        Shape shape;
    };

    /** The solids of a joint-form mechanism and its surroundings: the `geometry:`, `world:` and
        `allow_collision:` sections of a mechanism file (docs/yaml-format.md). */
    struct MechanismGeometry
    {
        std::vector<std::vector<Shape>> links;  ///< per link of the mechanism (may be empty)
        std::vector<Obstacle> obstacles;        ///< fixed in F_1
        /** Link pairs (i < j) never checked: the allowed ones and the adjacent ones (sharing a joint). */
        std::vector<std::pair<int, int>> ignored;

        bool empty() const;
        bool ignores(int a, int b) const;
    };

    /** Reads the geometry sections of a loaded mechanism file. A shape pose is
        {xyz: [x, y, z], rpy: [roll, pitch, yaw]} (fixed-axis X-Y-Z angles), either key optional;
        planar mechanisms may give xyz as [x, y], in the plane z = 0. A mesh `file` is relative to
        the mechanism file's folder, read by loadTriangleMesh. Throws InputError
        (file:line:column) for unknown keys or shapes, non-positive sizes, unreadable meshes, unknown links, or
        geometry on an equation-form file. */
    MechanismGeometry loadGeometry(const MechanismFile &file);
}
