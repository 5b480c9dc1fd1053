#include "singularis/mechanisms/Geometry.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "singularis/mechanisms/JointFormulation.h"
#include "singularis/mechanisms/YamlReader.h"

namespace singularis::mechanisms
{
    namespace
    {
        std::pair<int, int> ordered(int a, int b)
        {
            return {std::min(a, b), std::max(a, b)};
        }

        double positive(const YamlReader &in, const YAML::Node &node, const std::string &what)
        {
            const double v = in.number(node, what);
            if (!(v > 0.0))
                in.fail(node, "expected " + what + " as a positive number");
            return v;
        }

        Eigen::Isometry3d readPose(const YamlReader &in, const YAML::Node &node, bool planar)
        {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            if (!node)
                return pose;
            in.map(node, "'pose' ({xyz: [x, y, z], rpy: [roll, pitch, yaw]})");
            in.checkKeys(node, {"xyz", "rpy"}, "'pose'");
            if (const YAML::Node xyz = node["xyz"])
                pose.translation() = in.vector(xyz, planar && xyz.IsSequence() && xyz.size() == 2 ? 2 : 3, "'xyz'");
            if (const YAML::Node rpy = node["rpy"])
            {
                const Eigen::Vector3d a = in.vector(rpy, 3, "'rpy' (roll, pitch, yaw)");
                pose.linear() = (Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
            }
            return pose;
        }

        /** One shape; `extra` keys (an obstacle's name) are allowed besides the shape's own. */
        /** A mesh's `scale`: one factor for the three axes or one per axis (default 1). */
        Eigen::Vector3d readScale(const YamlReader &in, const YAML::Node &node)
        {
            if (!node)
                return Eigen::Vector3d::Ones();
            const Eigen::Vector3d scale = node.IsSequence() ? in.vector(node, 3, "'scale' ([sx, sy, sz] or one factor)")
                                                            : Eigen::Vector3d::Constant(in.number(node, "'scale'"));
            if (!(scale.minCoeff() > 0.0))
                in.fail(node, "expected 'scale' as positive factors");
            return scale;
        }

        Shape readShape(const YamlReader &in, const YAML::Node &node, bool planar, const std::vector<std::string> &extra,
                        const std::filesystem::path &folder)
        {
            in.map(node, "a shape ({shape: box|cylinder|capsule|sphere|mesh, ..., pose: {...}})");
            const YAML::Node typeNode = in.require(node, "shape", "a shape");
            const std::string type = in.string(typeNode, "'shape'");
            std::vector<std::string> keys = extra;
            keys.push_back("shape");
            keys.push_back("pose");
            Shape s;
            if (type == "box")
            {
                s.type = Shape::Type::Box;
                keys.push_back("size");
                in.checkKeys(node, keys, "a box");
                const YAML::Node size = in.require(node, "size", "a box");
                s.size = in.vector(size, 3, "'size' (the three full sides)");
                if (!(s.size.minCoeff() > 0.0))
                    in.fail(size, "expected 'size' as three positive sides");
            }
            else if (type == "cylinder" || type == "capsule")
            {
                s.type = type == "cylinder" ? Shape::Type::Cylinder : Shape::Type::Capsule;
                keys.insert(keys.end(), {"radius", "length"});
                in.checkKeys(node, keys, "a " + type);
                s.radius = positive(in, in.require(node, "radius", "a " + type), "'radius'");
                s.length = positive(in, in.require(node, "length", "a " + type), "'length'");
            }
            else if (type == "sphere")
            {
                s.type = Shape::Type::Sphere;
                keys.push_back("radius");
                in.checkKeys(node, keys, "a sphere");
                s.radius = positive(in, in.require(node, "radius", "a sphere"), "'radius'");
            }
            else if (type == "mesh")
            {
                s.type = Shape::Type::Mesh;
                keys.insert(keys.end(), {"file", "scale"});
                in.checkKeys(node, keys, "a mesh");
                const YAML::Node file = in.require(node, "file", "a mesh");
                const std::filesystem::path path = folder / in.string(file, "'file' (a mesh file)");
                const Eigen::Vector3d scale = readScale(in, node["scale"]);
                try
                {
                    s.mesh = std::make_shared<const TriangleMesh>(loadTriangleMesh(path.string(), scale));
                }
                catch (const std::runtime_error &e)
                {
                    in.fail(file, "cannot read the mesh '" + path.string() + "': " + e.what());
                }
            }
            else
                in.fail(typeNode, "unknown shape '" + type + "' (expected box, cylinder, capsule, sphere or mesh)");
            s.pose = readPose(in, node["pose"], planar);
            return s;
        }

        int link(const YamlReader &in, const YAML::Node &node, const Mechanism &m, const std::string &what)
        {
            const std::string name = in.string(node, what);
            const int index = m.linkIndex(name);
            if (index < 0)
                in.fail(node, what + " '" + name + "' is not in 'links'");
            return index;
        }
    }

    bool MechanismGeometry::empty() const
    {
        return obstacles.empty() &&
               std::all_of(links.begin(), links.end(), [](const std::vector<Shape> &s) { return s.empty(); });
    }

    bool MechanismGeometry::ignores(int a, int b) const
    {
        return std::binary_search(ignored.begin(), ignored.end(), ordered(a, b));
    }

    MechanismGeometry loadGeometry(const MechanismFile &file)
    {
        MechanismGeometry g;
        const YAML::Node &root = file.root;
        const std::filesystem::path folder = std::filesystem::path(file.path).parent_path();
        YamlReader in(file.path);
        in.readConstants(root["constants"]);
        const auto *joint = dynamic_cast<const JointFormulation *>(file.formulation.get());
        if (!joint)
        {
            for (const char *key : {"geometry", "world", "allow_collision"})
                if (root[key])
                    in.fail(root[key], std::string("'") + key + "' needs a joint-form mechanism ('kind', 'links', 'joints')");
            return g;
        }
        const Mechanism &m = joint->mechanism();
        g.links.resize(m.links.size());
        if (const YAML::Node geometry = root["geometry"])
        {
            in.map(geometry, "'geometry' (link: list of shapes)");
            in.checkKeys(geometry, m.links, "'geometry'");
            for (const auto &kv : geometry)
            {
                const int l = link(in, kv.first, m, "the link");
                in.sequence(kv.second, "the shapes of link '" + m.links[l] + "'");
                for (const auto &shape : kv.second)
                    g.links[l].push_back(readShape(in, shape, m.planar, {}, folder));
            }
        }
        if (const YAML::Node world = root["world"])
        {
            in.map(world, "'world'");
            in.checkKeys(world, {"obstacles"}, "'world'");
            const YAML::Node obstacles = in.require(world, "obstacles", "'world'");
            in.sequence(obstacles, "'obstacles' (a list of named shapes)");
            for (const auto &o : obstacles)
            {
                in.map(o, "an obstacle ({name: ..., shape: ..., pose: {...}})");
                const std::string name = in.identifier(in.require(o, "name", "an obstacle"), "the obstacle's name");
                for (const Obstacle &other : g.obstacles)
                    if (other.name == name)
                        in.fail(o["name"], "obstacle name '" + name + "' is already used");
                if (m.linkIndex(name) >= 0)
                    in.fail(o["name"], "obstacle name '" + name + "' is the name of a link");
                g.obstacles.push_back({name, readShape(in, o, m.planar, {"name"}, folder)});
            }
        }
        for (const Joint &j : m.joints)
            g.ignored.push_back(ordered(j.first, j.second));
        if (const YAML::Node allow = root["allow_collision"])
        {
            in.sequence(allow, "'allow_collision' (a list of link pairs [a, b])");
            for (const auto &pair : allow)
            {
                if (!pair.IsSequence() || pair.size() != 2)
                    in.fail(pair, "expected a link pair [a, b] in 'allow_collision'");
                const int a = link(in, pair[0], m, "the link"), b = link(in, pair[1], m, "the link");
                if (a == b)
                    in.fail(pair, "expected two different links in 'allow_collision'");
                g.ignored.push_back(ordered(a, b));
            }
        }
        std::sort(g.ignored.begin(), g.ignored.end());
        g.ignored.erase(std::unique(g.ignored.begin(), g.ignored.end()), g.ignored.end());
        return g;
    }
}
