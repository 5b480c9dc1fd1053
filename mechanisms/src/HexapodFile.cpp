#include "singularis/mechanisms/HexapodFile.h"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace singularis::mechanisms
{
    namespace
    {
        std::array<Eigen::Vector3d, 6> anchors(const YamlReader &in, const YAML::Node &node, const std::string &what)
        {
            in.sequence(node, "'" + what + "' (six [x, y, z])");
            if (node.size() != 6)
                in.fail(node, "expected '" + what + "' as a list of six anchor points [x, y, z], got " +
                                  std::to_string(node.size()));
            std::array<Eigen::Vector3d, 6> points;
            for (std::size_t i = 0; i < 6; ++i)
                points[i] = in.vector(node[i], 3, "anchor " + std::to_string(i + 1) + " of '" + what + "'");
            // Anchors on one line ℓ (or at one point): every leg line meets ℓ, so no leg force has a
            // moment about ℓ and J (6.3) is singular at every pose.
            // In units of the largest coordinate, so that no square overflows.
            double size = 0.0;
            for (const Eigen::Vector3d &p : points)
                size = std::max(size, p.lpNorm<Eigen::Infinity>());
            size = size > 0.0 ? size : 1.0;
            Eigen::Vector3d centre = Eigen::Vector3d::Zero();
            for (const Eigen::Vector3d &p : points)
                centre += p / size / 6.0;
            Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
            for (const Eigen::Vector3d &p : points)
                scatter += (p / size - centre) * (p / size - centre).transpose();
            const Eigen::Vector3d spread = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues();  // ascending
            const std::string singular = ": every leg meets it, so J (6.3) is singular at every pose and the legs can "
                                         "balance no moment about it; spread the anchors out";
            if (!(spread[2] > 1e-20 * std::max(1.0, centre.squaredNorm())))
                in.fail(node, "the six anchors of '" + what + "' are one point" + singular);
            if (!(spread[1] > 1e-10 * spread[2]))
                in.fail(node, "the six anchors of '" + what + "' lie on one line" + singular);
            return points;
        }

        /** One [lo, hi] for all legs, or six. */
        std::array<solver::Interval, 6> limits(const YamlReader &in, const YAML::Node &node, const std::string &what)
        {
            in.sequence(node, "'" + what + "' ([lo, hi] or six [lo, hi])");
            std::array<solver::Interval, 6> out;
            if (node.size() == 2 && node[0].IsScalar())
            {
                out.fill(in.range(node, "'" + what + "'"));
                return out;
            }
            if (node.size() != 6)
                in.fail(node, "expected '" + what + "' as one pair [lo, hi] for all legs or six pairs, got " +
                                  std::to_string(node.size()) + " entries");
            for (std::size_t i = 0; i < 6; ++i)
                out[i] = in.range(node[i], "'" + what + "' of leg " + std::to_string(i + 1));
            return out;
        }

        /** The pair of leg i in a limits list of six pairs, or the list when one pair holds for all. */
        YAML::Node limitNode(const YAML::Node &limits, std::size_t i)
        {
            return limits.size() == 6 ? limits[i] : limits;
        }

        /** " (leg i + 1)" for a list of six pairs; "" for one pair. */
        std::string ofLeg(const YAML::Node &limits, std::size_t i)
        {
            return limits.size() == 6 ? " (leg " + std::to_string(i + 1) + ")" : std::string();
        }

        /** E: a positive scalar (E = shape·I) or a symmetric positive-definite 6×6 matrix. `label`
            names the ellipsoid in messages ("wrench" or "contact wrench"). */
        Matrix6d shape(const YamlReader &in, const YAML::Node &node, const std::string &label)
        {
            const std::string what = "the " + label + " 'shape'";
            Matrix6d E;
            if (node.IsScalar())
            {
                const double s = in.number(node, what + " (a positive scalar or a 6x6 matrix)");
                if (!(s > 0.0))
                    in.fail(node, "expected " + what + " scalar to be positive (E = shape * I)");
                return s * Matrix6d::Identity();
            }
            if (!node.IsSequence() || node.size() != 6)
                in.fail(node, "expected " + what + " as a positive scalar or a 6x6 matrix (six rows of six numbers)");
            for (int r = 0; r < 6; ++r)
            {
                if (!node[r].IsSequence() || node[r].size() != 6)
                    in.fail(node[r], "expected row " + std::to_string(r + 1) + " of " + what + " as a list of 6 numbers");
                for (int c = 0; c < 6; ++c)
                    E(r, c) = in.number(node[r][c], "an entry of " + what);
            }
            if (!E.isApprox(E.transpose(), 1e-12))
                in.fail(node, "expected " + what + " to be a symmetric matrix");
            if (Eigen::SelfAdjointEigenSolver<Matrix6d>(E).eigenvalues().minCoeff() <= 0.0)
                in.fail(node, "expected " + what + " to be positive definite");
            return E;
        }

        /** The ellipsoid of the `wrench` or `contact_wrench` key. */
        WrenchEllipsoid wrench(const YamlReader &in, const YAML::Node &node, const std::string &key)
        {
            const std::string label = key == "wrench" ? "wrench" : "contact wrench";
            const std::string where = "'" + key + "'";
            in.map(node, where + " ({center: [fx, fy, fz, mx, my, mz], shape: E, frame: base|platform|com})");
            in.checkKeys(node, {"center", "shape", "frame", "com"}, where);
            WrenchEllipsoid w;
            const YAML::Node center = in.require(node, "center", where);
            if (!center.IsSequence() || center.size() != 6)
                in.fail(center, "expected the " + label + " 'center' as a list of 6 numbers (f; m)");
            for (int i = 0; i < 6; ++i)
                w.center[i] = in.number(center[i], "the " + label + " 'center'");
            w.shape = shape(in, in.require(node, "shape", where), label);
            const YAML::Node frame = node["frame"];
            const std::string f = frame ? in.string(frame, "the " + label + " 'frame'") : "base";
            if (f == "base")
                w.frame = WrenchFrame::Base;
            else if (f == "platform")
                w.frame = WrenchFrame::Platform;
            else if (f == "com")
                w.frame = WrenchFrame::Com;
            else
                in.fail(frame, "unknown " + label + " frame '" + f + "' (expected base, platform or com)");
            if (const YAML::Node com = node["com"])
            {
                if (w.frame != WrenchFrame::Com)
                    in.fail(com, "'com' is only used with 'frame: com'");
                w.com = in.vector(com, 3, "the centre of mass 'com' (in the platform frame)");
            }
            else if (w.frame == WrenchFrame::Com)
                in.fail(node, "'frame: com' needs 'com: [x, y, z]', the centre of mass in the platform frame");
            return w;
        }
    }

    bool isHexapodFile(const std::string &path)
    {
        try
        {
            const YAML::Node root = YAML::LoadFile(path);
            return root.IsMap() && root["hexapod"];
        }
        catch (const std::exception &)  // YAML errors, and reading a directory
        {
            return false;
        }
    }

    Hexapod readHexapod(const YamlReader &in, const YAML::Node &section)
    {
        in.map(section, "'hexapod'");
        in.checkKeys(section,
                     {"legs", "units", "base_anchors", "platform_anchors", "length_limits", "force_limits", "wrench",
                      "contact_wrench", "orientation"},
                     "'hexapod'");
        Hexapod h;
        const YAML::Node legs = in.require(section, "legs", "'hexapod'");
        const std::string l = in.string(legs, "'legs'");
        if (l != "cable" && l != "rigid")
            in.fail(legs, "unknown legs '" + l + "' (expected cable or rigid)");
        h.legs = l == "cable" ? Hexapod::Legs::Cable : Hexapod::Legs::Rigid;
        if (const YAML::Node units = section["units"])
        {
            h.units = in.string(units, "'units'");
            if (h.units != "mm" && h.units != "cm" && h.units != "m")
                in.fail(units, "unknown units '" + h.units + "' (expected mm, cm or m)");
        }
        if (const YAML::Node o = section["orientation"])
            if (in.string(o, "'orientation'") != "tilt_torsion")
                in.fail(o, "unknown orientation '" + o.Scalar() + "' (expected tilt_torsion)");
        h.base = anchors(in, in.require(section, "base_anchors", "'hexapod'"), "base_anchors");
        h.platform = anchors(in, in.require(section, "platform_anchors", "'hexapod'"), "platform_anchors");
        const YAML::Node lengthNode = in.require(section, "length_limits", "'hexapod'");
        h.lengthLimits = limits(in, lengthNode, "length_limits");
        for (std::size_t i = 0; i < 6; ++i)
            if (!(h.lengthLimits[i].lo > 0.0))
                in.fail(limitNode(lengthNode, i), "expected positive leg lengths in 'length_limits'" + ofLeg(lengthNode, i));
        const YAML::Node forceNode = in.require(section, "force_limits", "'hexapod'");
        h.forceLimits = limits(in, forceNode, "force_limits");
        if (h.legs == Hexapod::Legs::Cable)
            for (std::size_t i = 0; i < 6; ++i)
                if (h.forceLimits[i].lo < 0.0)
                    in.fail(limitNode(forceNode, i),
                            "cables only pull: expected non-negative tensions in 'force_limits'" + ofLeg(forceNode, i));
        h.wrench = wrench(in, in.require(section, "wrench", "'hexapod'"), "wrench");
        if (const YAML::Node contact = section["contact_wrench"])
        {
            // Sect. 6.5: w = w_w + w_c lies in K_w ⊕ K_c, bounded by one ellipsoid in their common frame.
            try
            {
                h.wrench = minkowskiSumBound(h.wrench, wrench(in, contact, "contact_wrench"));
            }
            catch (const std::invalid_argument &)
            {
                in.fail(contact["frame"] ? contact["frame"] : contact,
                        "expected 'contact_wrench' in the frame of 'wrench' (the same 'frame' and 'com'): the "
                        "Minkowski-sum bound is taken in one frame");
            }
        }
        return h;
    }

    HexapodFile loadHexapodFile(const std::string &path)
    {
        HexapodFile file;
        file.path = path;
        file.root = loadYamlFile(path);
        YamlReader in(path);
        const YAML::Node &root = file.root;
        in.map(root, "a hexapod file");
        if (!root["hexapod"])
            in.fail(root, "expected a hexapod file, with a 'hexapod:' section (docs/yaml-format.md §10); this one has none");
        in.checkKeys(root, {"name", "description", "constants", "hexapod", "planning"}, "a hexapod file");
        file.name = in.string(in.require(root, "name", "a hexapod file"), "'name'");
        if (const YAML::Node d = root["description"])
            file.description = in.string(d, "'description'");
        in.readConstants(root["constants"]);
        file.constants = in.constants();
        // The pose coordinates are the planning equations' variables: a constant may not hide one.
        if (const YAML::Node constants = root["constants"])
            for (const auto &kv : constants)
                for (const std::string &pose : kPoseCoordinateNames)
                    if (kv.first.Scalar() == pose)
                        in.fail(kv.first, "constant '" + kv.first.Scalar() +
                                              "' has the name of a pose coordinate (x, y, z, phi, theta, sigma): rename it");
        file.hexapod = readHexapod(in, in.require(root, "hexapod", "a hexapod file"));
        return file;
    }
}
