#include "singularis/mechanisms/JointFormulation.h"

#include <cmath>
#include <functional>
#include <numeric>
#include <queue>
#include <stdexcept>

#include <Eigen/Geometry>

namespace singularis::mechanisms
{
    using solver::Expression;

    namespace
    {
        int findRoot(std::vector<int> &parent, int i)
        {
            while (parent[i] != i)
                i = parent[i] = parent[parent[i]];
            return i;
        }

        Expression dot(const std::array<Expression, 3> &a, const std::array<Expression, 3> &b)
        {
            return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        }

        std::array<Expression, 3> cross(const std::array<Expression, 3> &a, const std::array<Expression, 3> &b)
        {
            return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
        }

        /** Minimal rotation taking `from` onto `to` (both unit). */
        Eigen::Matrix3d alignRotation(const Eigen::Vector3d &from, const Eigen::Vector3d &to)
        {
            return Eigen::Quaterniond::FromTwoVectors(from, to).toRotationMatrix();
        }

        Eigen::Matrix3d rotationVector(double rx, double ry, double rz)
        {
            const Eigen::Vector3d r(rx, ry, rz);
            const double angle = r.norm();
            if (angle < 1e-15)
                return Eigen::Matrix3d::Identity();
            return Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
        }
    }

    JointFormulation::JointFormulation(Mechanism mechanism) : mechanism_(std::move(mechanism))
    {
        name_ = mechanism_.name;
        buildTree();
        buildRotations();
        buildPositions();
        buildConstraints();
        buildCoordinates();
        buildLimits();
        buildVelocityEquation();
    }

    void JointFormulation::buildTree()
    {
        const int nLinks = static_cast<int>(mechanism_.links.size());
        const int nJoints = static_cast<int>(mechanism_.joints.size());
        parentEdge_.assign(nLinks, -1);
        std::vector<bool> visited(nLinks, false), used(nJoints, false);
        std::queue<int> open;
        open.push(0);
        visited[0] = true;
        while (!open.empty())
        {
            const int link = open.front();
            open.pop();
            for (int j = 0; j < nJoints; ++j)
            {
                const Joint &joint = mechanism_.joints[j];
                if (used[j] || (joint.first != link && joint.second != link))
                    continue;
                const int other = joint.first == link ? joint.second : joint.first;
                if (visited[other])
                    continue;
                used[j] = true;
                visited[other] = true;
                parentEdge_[other] = static_cast<int>(tree_.size());
                tree_.push_back({j, link, other});
                open.push(other);
            }
        }
        for (int l = 0; l < nLinks; ++l)
            if (!visited[l])
                throw std::invalid_argument("link '" + mechanism_.links[l] + "' is not connected to the ground");
        for (int j = 0; j < nJoints; ++j)
            if (!used[j])
                chords_.push_back(j);
    }

    void JointFormulation::buildRotations()
    {
        const int nLinks = static_cast<int>(mechanism_.links.size());
        // Prismatic joints keep the relative rotation of their links (3.4): one rotation per group.
        std::vector<int> parent(nLinks);
        std::iota(parent.begin(), parent.end(), 0);
        for (const Joint &joint : mechanism_.joints)
            if (joint.type == JointType::Prismatic)
            {
                const int a = findRoot(parent, joint.first), b = findRoot(parent, joint.second);
                if (a != b)
                    parent[std::max(a, b)] = std::min(a, b);  // the ground (0) stays a root
            }
        rotationGroup_.assign(nLinks, -1);
        std::vector<int> groupOfRoot(nLinks, -1);
        for (int l = 0; l < nLinks; ++l)
        {
            const int root = findRoot(parent, l);
            if (groupOfRoot[root] < 0)
            {
                groupOfRoot[root] = static_cast<int>(groupRepresentative_.size());
                groupRepresentative_.push_back(l);
            }
            rotationGroup_[l] = groupOfRoot[root];
        }

        const std::size_t nGroups = groupRepresentative_.size();
        groupRotation_.resize(nGroups);
        rotationVariable_.assign(nGroups, -1);
        for (std::size_t g = 0; g < nGroups; ++g)
        {
            Mat &R = groupRotation_[g];
            if (g == 0)
            {
                for (int i = 0; i < 3; ++i)
                    for (int k = 0; k < 3; ++k)
                        R[i][k] = i == k ? 1.0 : 0.0;
                continue;
            }
            const std::string &link = mechanism_.links[groupRepresentative_[g]];
            if (mechanism_.planar)
            {
                // R_j = [c −s; s c] with c² + s² = 1, Eq. (3.23).
                const int c = system_.addVariable(link + ".c", {-1.0, 1.0});
                const int s = system_.addVariable(link + ".s", {-1.0, 1.0});
                rotationVariable_[g] = c;
                const Expression ce = Expression::variable(c), se = Expression::variable(s);
                R = {Vec{ce, -se, 0.0}, Vec{se, ce, 0.0}, Vec{0.0, 0.0, 1.0}};
                system_.addEquation(ce * ce + se * se - 1.0, "rotation " + link + " (3.23)");
                continue;
            }
            // R_j = [s t w] by columns, Eqs. (3.8)–(3.11).
            for (int i = 0; i < 3; ++i)
                for (int k = 0; k < 3; ++k)
                {
                    const int v = system_.addVariable(link + ".r" + std::to_string(i + 1) + std::to_string(k + 1),
                                                      {-1.0, 1.0});
                    if (i == 0 && k == 0)
                        rotationVariable_[g] = v;
                    R[i][k] = Expression::variable(v);
                }
            const Vec s{R[0][0], R[1][0], R[2][0]}, t{R[0][1], R[1][1], R[2][1]}, w{R[0][2], R[1][2], R[2][2]};
            system_.addEquation(dot(s, s) - 1.0, "rotation " + link + " (3.8)");
            system_.addEquation(dot(t, t) - 1.0, "rotation " + link + " (3.9)");
            system_.addEquation(dot(s, t), "rotation " + link + " (3.10)");
            const Vec sxt = cross(s, t);
            for (int i = 0; i < 3; ++i)
                system_.addEquation(sxt[i] - w[i], "rotation " + link + " (3.11)");
        }

        // Prismatic displacements.
        double size = 1.0;
        for (const Joint &joint : mechanism_.joints)
            size += joint.atFirst.norm() + joint.atSecond.norm();
        displacementVariable_.assign(mechanism_.joints.size(), -1);
        for (std::size_t j = 0; j < mechanism_.joints.size(); ++j)
        {
            const Joint &joint = mechanism_.joints[j];
            if (joint.type != JointType::Prismatic)
                continue;
            const solver::Interval range = joint.limits ? *joint.limits : solver::Interval{-4.0 * size, 4.0 * size};
            displacementVariable_[j] = system_.addVariable(joint.name, range);
        }
    }

    JointFormulation::Vec JointFormulation::rotate(int link, const Eigen::Vector3d &v) const
    {
        const Mat &R = groupRotation_[rotationGroup_[link]];
        Vec out;
        for (int i = 0; i < 3; ++i)
            out[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2];
        return out;
    }

    JointFormulation::Vec JointFormulation::jointOffset(int j) const
    {
        const Joint &joint = mechanism_.joints[j];
        Vec p = rotate(joint.first, joint.atFirst);
        if (joint.type == JointType::Prismatic)
        {
            const Vec d = rotate(joint.first, joint.axisFirst);
            const Expression dj = Expression::variable(displacementVariable_[j]);
            for (int i = 0; i < 3; ++i)
                p[i] = p[i] + dj * d[i];
        }
        return p;
    }

    JointFormulation::Vec JointFormulation::jointPoint(int j) const
    {
        Vec p = jointOffset(j);
        for (int i = 0; i < 3; ++i)
            p[i] = origin_[mechanism_.joints[j].first][i] + p[i];
        return p;
    }

    void JointFormulation::buildPositions()
    {
        // r_j along the spanning tree: the joint point seen from the parent equals the one seen from the
        // child, Eqs. (3.1), (3.3), (3.5), (3.7); the r_j are thereby eliminated (CUIK's loop technique).
        origin_.assign(mechanism_.links.size(), Vec{0.0, 0.0, 0.0});
        for (const TreeEdge &edge : tree_)
        {
            const Joint &joint = mechanism_.joints[edge.joint];
            Vec &r = origin_[edge.child];
            if (edge.parent == joint.first)
            {
                const Vec p = jointPoint(edge.joint);
                const Vec q = rotate(joint.second, joint.atSecond);
                for (int i = 0; i < 3; ++i)
                    r[i] = p[i] - q[i];
            }
            else
            {
                // The child is the first link: r_first = P (from the second link) − R_first (at + d·axis).
                const Vec local = jointOffset(edge.joint);
                const Vec q = rotate(joint.second, joint.atSecond);
                for (int i = 0; i < 3; ++i)
                    r[i] = origin_[joint.second][i] + q[i] - local[i];
            }
        }
    }

    void JointFormulation::buildConstraints()
    {
        const int dims = mechanism_.planar ? 2 : 3;
        const char *axisName[3] = {"x", "y", "z"};
        for (int j : chords_)
        {
            const Joint &joint = mechanism_.joints[j];
            const Vec p = jointPoint(j);
            const Vec q = rotate(joint.second, joint.atSecond);
            for (int i = 0; i < dims; ++i)
                system_.addEquation(p[i] - (origin_[joint.second][i] + q[i]),
                                    "loop " + joint.name + " (" + axisName[i] + ")");
        }
        if (mechanism_.planar)
            return;
        for (const Joint &joint : mechanism_.joints)
        {
            if (joint.type != JointType::Revolute && joint.type != JointType::Universal)
                continue;
            if (rotationGroup_[joint.first] == rotationGroup_[joint.second])
                throw std::invalid_argument("joint '" + joint.name +
                                            "' connects links whose relative rotation prismatic joints fix");
            const Vec b = rotate(joint.second, joint.axisSecond);
            if (joint.type == JointType::Universal)
            {
                system_.addEquation(dot(rotate(joint.first, joint.axisFirst), b), "universal " + joint.name + " (3.6)");
                continue;
            }
            // Axis coincidence (3.2) as two independent equations: R_b d_b ⟂ R_a e_1, R_a e_2.
            const Eigen::Vector3d e1 = joint.axisFirst.unitOrthogonal();
            const Eigen::Vector3d e2 = joint.axisFirst.cross(e1);
            system_.addEquation(dot(rotate(joint.first, e1), b), "revolute " + joint.name + " axis (3.2)");
            system_.addEquation(dot(rotate(joint.first, e2), b), "revolute " + joint.name + " axis (3.2)");
        }
    }

    void JointFormulation::buildCoordinates()
    {
        zeroRotation_.assign(mechanism_.joints.size(), Eigen::Matrix3d::Identity());
        for (std::size_t j = 0; j < mechanism_.joints.size(); ++j)
        {
            const Joint &joint = mechanism_.joints[j];
            NamedCoordinate c;
            c.name = joint.name;
            c.isInput = joint.actuated;
            if (joint.type == JointType::Prismatic)
            {
                c.type = NamedCoordinate::Type::Value;
                c.value = Expression::variable(displacementVariable_[j]);
            }
            else if (joint.type == JointType::Revolute)
            {
                c.type = NamedCoordinate::Type::Angle;
                if (mechanism_.planar)
                {
                    // θ_b − θ_a from the (c, s) of both links.
                    const Mat &A = groupRotation_[rotationGroup_[joint.first]];
                    const Mat &B = groupRotation_[rotationGroup_[joint.second]];
                    c.cosine = A[0][0] * B[0][0] + A[1][0] * B[1][0];
                    c.sine = A[0][0] * B[1][0] - A[1][0] * B[0][0];
                }
                else
                {
                    // R_a^T R_b = Rot(d_a, θ)·C0 with C0 d_b = d_a; θ from a unit e ⟂ d_a.
                    zeroRotation_[j] = alignRotation(joint.axisSecond, joint.axisFirst);
                    const Eigen::Vector3d e = joint.axisFirst.unitOrthogonal();
                    const Vec moved = rotate(joint.second, zeroRotation_[j].transpose() * e);
                    c.cosine = dot(rotate(joint.first, e), moved);
                    c.sine = dot(rotate(joint.first, joint.axisFirst.cross(e)), moved);
                }
            }
            else
                continue;
            coordinates_.push_back(c);
        }

        const Output &out = mechanism_.output;
        if (out.type == Output::Type::None)
            return;
        Vec position = origin_[out.link];
        if (out.type == Output::Type::Point)
        {
            const Vec local = rotate(out.link, out.at);
            for (int i = 0; i < 3; ++i)
                position[i] = position[i] + local[i];
        }
        const int dims = mechanism_.planar ? 2 : 3;
        const char *axisName[3] = {"out.x", "out.y", "out.z"};
        for (int i = 0; i < dims; ++i)
        {
            NamedCoordinate c;
            c.name = axisName[i];
            c.value = position[i];
            c.isOutput = true;
            coordinates_.push_back(c);
        }
        if (out.type != Output::Type::Pose)
            return;
        const Mat &R = groupRotation_[rotationGroup_[out.link]];
        if (mechanism_.planar)
        {
            NamedCoordinate c;
            c.name = "out.theta";
            c.type = NamedCoordinate::Type::Angle;
            c.cosine = R[0][0];
            c.sine = R[1][0];
            c.isOutput = true;
            coordinates_.push_back(c);
            return;
        }
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 3; ++k)
                outputRotation_[i][k] = R[i][k];
        const char *angleName[3] = {"out.phi", "out.theta", "out.sigma"};
        for (int i = 0; i < 3; ++i)
        {
            NamedCoordinate c;
            c.name = angleName[i];
            c.type = NamedCoordinate::Type::Orientation;
            c.orientationComponent = i;
            c.isOutput = true;
            coordinates_.push_back(c);
        }
    }

    void JointFormulation::buildLimits()
    {
        for (std::size_t j = 0; j < mechanism_.joints.size(); ++j)
        {
            const Joint &joint = mechanism_.joints[j];
            if (!joint.limits)
                continue;
            const double mid = joint.limits->mid(), half = 0.5 * joint.limits->width();
            if (joint.type == JointType::Prismatic)
            {
                // (d − m)² + s² = h², Eq. (4.14).
                const int s = system_.addVariable(joint.name + ".s", {0.0, half});
                const Expression d = Expression::variable(displacementVariable_[j]) - mid;
                const Expression se = Expression::variable(s);
                system_.addEquation(d * d + se * se - half * half, "limits " + joint.name + " (4.14)");
                continue;
            }
            // cos(θ − mid) = t² + cos(half), Eqs. (4.10)–(4.13), the limit centred by rotating k_i.
            const NamedCoordinate &c = coordinates_[coordinateIndex(joint.name)];
            const int t = system_.addVariable(joint.name + ".t", {0.0, std::sqrt(1.0 - std::cos(half))});
            const Expression te = Expression::variable(t);
            system_.addEquation(c.cosine * std::cos(mid) + c.sine * std::sin(mid) - te * te - std::cos(half),
                                "limits " + joint.name + " (4.13)");
        }
    }

    std::vector<std::vector<Expression>> JointFormulation::jointTwists(int j) const
    {
        const Joint &joint = mechanism_.joints[j];
        const Vec p = jointPoint(j);
        std::vector<Vec> directions;
        switch (joint.type)
        {
            case JointType::Revolute:
            case JointType::Prismatic:
                directions.push_back(rotate(joint.first, joint.axisFirst));
                break;
            case JointType::Universal:
                directions.push_back(rotate(joint.first, joint.axisFirst));
                directions.push_back(rotate(joint.second, joint.axisSecond));
                break;
            case JointType::Spherical:
                for (int i = 0; i < 3; ++i)
                    directions.push_back(Vec{i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0});
                break;
        }
        std::vector<std::vector<Expression>> twists;
        for (const Vec &d : directions)
        {
            if (mechanism_.planar)
            {
                // (3.30): a unit rotation about P moves the origin point with velocity (y, −x).
                if (joint.type == JointType::Prismatic)
                    twists.push_back({d[0], d[1], 0.0});
                else
                    twists.push_back({p[1], -p[0], 1.0});
                continue;
            }
            if (joint.type == JointType::Prismatic)
                twists.push_back({d[0], d[1], d[2], 0.0, 0.0, 0.0});
            else
            {
                const Vec m = cross(p, d);
                twists.push_back({m[0], m[1], m[2], d[0], d[1], d[2]});
            }
        }
        return twists;
    }

    void JointFormulation::buildVelocityEquation()
    {
        const bool planar = mechanism_.planar;
        const int twistDim = planar ? 3 : 6;
        const int outDim = mechanism_.outputDimension();
        VelocityEquation &L = velocity_;

        // Columns m = (m_u, m_v, m_p).
        static const char *pointNames[3] = {"v.x", "v.y", "v.z"};
        static const char *spatialPose[6] = {"v.x", "v.y", "v.z", "w.x", "w.y", "w.z"};
        for (int i = 0; i < outDim; ++i)
        {
            L.outputColumns.push_back(i);
            if (mechanism_.output.type == Output::Type::Pose)
                L.columnNames.push_back(planar ? (i < 2 ? pointNames[i] : "w") : spatialPose[i]);
            else
                L.columnNames.push_back(pointNames[i]);
        }
        std::vector<std::vector<int>> jointColumns(mechanism_.joints.size());
        std::vector<std::vector<std::vector<Expression>>> twists(mechanism_.joints.size());
        for (int pass = 0; pass < 2; ++pass)  // actuated joints first, then passive ones
            for (std::size_t j = 0; j < mechanism_.joints.size(); ++j)
            {
                const Joint &joint = mechanism_.joints[j];
                if (joint.actuated != (pass == 0))
                    continue;
                twists[j] = jointTwists(static_cast<int>(j));
                static const char *uNames[2] = {".a", ".b"};
                static const char *sNames[3] = {".x", ".y", ".z"};
                for (std::size_t k = 0; k < twists[j].size(); ++k)
                {
                    const int column = static_cast<int>(L.columnNames.size());
                    jointColumns[j].push_back(column);
                    (pass == 0 ? L.inputColumns : L.passiveColumns).push_back(column);
                    std::string suffix;
                    if (joint.type == JointType::Universal)
                        suffix = uNames[k];
                    else if (joint.type == JointType::Spherical)
                        suffix = sNames[k];
                    L.columnNames.push_back(joint.name + suffix);
                }
            }
        L.cols = static_cast<int>(L.columnNames.size());

        // Signed joint counts along the tree from the ground to a link: the relative twist of a joint's
        // second link with respect to its first is +S·ω.
        auto pathCoefficients = [&](int link, int sign, std::vector<int> &coef) {
            while (parentEdge_[link] >= 0)
            {
                const TreeEdge &edge = tree_[parentEdge_[link]];
                coef[edge.joint] += mechanism_.joints[edge.joint].second == edge.child ? sign : -sign;
                link = edge.parent;
            }
        };

        std::vector<std::vector<Expression>> rowBlocks;
        auto addBlock = [&](const std::vector<int> &coef, int dims, const std::function<Expression(int, int, int)> &entry) {
            for (int k = 0; k < dims; ++k)
            {
                std::vector<Expression> row(L.cols, Expression(0.0));
                for (std::size_t j = 0; j < coef.size(); ++j)
                    if (coef[j] != 0)
                        for (std::size_t s = 0; s < jointColumns[j].size(); ++s)
                            row[jointColumns[j][s]] = static_cast<double>(coef[j]) * entry(static_cast<int>(j), static_cast<int>(s), k);
                rowBlocks.push_back(std::move(row));
            }
        };
        auto twistEntry = [&](int j, int s, int k) { return twists[j][s][k]; };

        // Output rows first, as in (3.27): −m_u + Σ ω_i S_i (or the velocity of the output point).
        if (outDim > 0)
        {
            std::vector<int> coef(mechanism_.joints.size(), 0);
            pathCoefficients(mechanism_.output.link, 1, coef);
            const std::size_t first = rowBlocks.size();
            if (mechanism_.output.type == Output::Type::Pose)
                addBlock(coef, twistDim, twistEntry);
            else
            {
                Vec point = origin_[mechanism_.output.link];
                const Vec local = rotate(mechanism_.output.link, mechanism_.output.at);
                for (int i = 0; i < 3; ++i)
                    point[i] = point[i] + local[i];
                // Velocity of the point under a unit twist (v_O; ω): v_O + ω × p.
                addBlock(coef, planar ? 2 : 3, [&](int j, int s, int k) -> Expression {
                    const auto &S = twists[j][s];
                    if (planar)
                        return k == 0 ? S[0] - S[2] * point[1] : S[1] + S[2] * point[0];
                    const Vec w{S[3], S[4], S[5]};
                    return S[k] + cross(w, point)[k];
                });
            }
            for (int i = 0; i < outDim; ++i)
                rowBlocks[first + i][L.outputColumns[i]] = -1.0;
        }
        // Twist-loop equations (3.12): T_second(tree) − T_first(tree) − S_chord ω_chord = 0.
        for (int j : chords_)
        {
            std::vector<int> coef(mechanism_.joints.size(), 0);
            pathCoefficients(mechanism_.joints[j].second, 1, coef);
            pathCoefficients(mechanism_.joints[j].first, -1, coef);
            coef[j] -= 1;
            addBlock(coef, twistDim, twistEntry);
        }
        L.rows = static_cast<int>(rowBlocks.size());
        for (auto &row : rowBlocks)
            for (auto &e : row)
                L.entries.push_back(std::move(e));
    }

    Eigen::Isometry3d JointFormulation::linkPose(int link, const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        const Mat &R = groupRotation_[rotationGroup_[link]];
        for (int i = 0; i < 3; ++i)
        {
            pose.translation()[i] = origin_[link][i].evaluate(q.data());
            for (int k = 0; k < 3; ++k)
                pose.linear()(i, k) = R[i][k].evaluate(q.data());
        }
        return pose;
    }

    std::vector<std::pair<std::string, solver::Interval>> JointFormulation::generatorCoordinates() const
    {
        const solver::Interval turn{-M_PI, M_PI};
        std::vector<std::pair<std::string, solver::Interval>> generators;
        for (std::size_t j = 0; j < mechanism_.joints.size(); ++j)
        {
            const Joint &joint = mechanism_.joints[j];
            if (joint.type == JointType::Prismatic)
                generators.emplace_back(joint.name, system_.variable(displacementVariable_[j]).range);
            else if (joint.type == JointType::Revolute)
                generators.emplace_back(joint.name, joint.limits ? *joint.limits : turn);
            else
                for (const char *axis : {".rx", ".ry", ".rz"})
                    generators.emplace_back(joint.name + axis, turn);
        }
        return generators;
    }

    Eigen::VectorXd JointFormulation::initialGuess(const std::map<std::string, double> &coordinates) const
    {
        auto value = [&](const std::string &key, double fallback) {
            const auto it = coordinates.find(key);
            return it == coordinates.end() ? fallback : it->second;
        };
        Eigen::VectorXd q = system_.boxCentre();
        for (std::size_t j = 0; j < mechanism_.joints.size(); ++j)
            if (displacementVariable_[j] >= 0)
                q[displacementVariable_[j]] = value(mechanism_.joints[j].name, q[displacementVariable_[j]]);

        // Rotations along the tree from the joint coordinates (S and U joints: a rotation vector).
        std::vector<Eigen::Matrix3d> R(groupRepresentative_.size(), Eigen::Matrix3d::Identity());
        std::vector<bool> done(groupRepresentative_.size(), false);
        done[0] = true;
        for (const TreeEdge &edge : tree_)
        {
            const Joint &joint = mechanism_.joints[edge.joint];
            const int gp = rotationGroup_[edge.parent], gc = rotationGroup_[edge.child];
            if (done[gc])
                continue;
            Eigen::Matrix3d relative = Eigen::Matrix3d::Identity();  // R_first^T R_second
            if (joint.type == JointType::Revolute)
                relative = Eigen::AngleAxisd(value(joint.name, 0.0), joint.axisFirst).toRotationMatrix() *
                           zeroRotation_[edge.joint];
            else if (joint.type != JointType::Prismatic)
                relative = rotationVector(value(joint.name + ".rx", 0.0), value(joint.name + ".ry", 0.0),
                                          value(joint.name + ".rz", 0.0));
            R[gc] = edge.parent == joint.first ? Eigen::Matrix3d(R[gp] * relative)
                                               : Eigen::Matrix3d(R[gp] * relative.transpose());
            done[gc] = true;
        }
        for (std::size_t g = 1; g < groupRepresentative_.size(); ++g)
        {
            const int v = rotationVariable_[g];
            if (mechanism_.planar)
            {
                q[v] = R[g](0, 0);
                q[v + 1] = R[g](1, 0);
            }
            else
                for (int i = 0; i < 3; ++i)
                    for (int k = 0; k < 3; ++k)
                        q[v + 3 * i + k] = R[g](i, k);
        }
        // Limit auxiliaries from the joint values, Eqs. (4.13)–(4.14).
        for (std::size_t j = 0; j < mechanism_.joints.size(); ++j)
        {
            const Joint &joint = mechanism_.joints[j];
            if (!joint.limits)
                continue;
            const double mid = joint.limits->mid(), half = 0.5 * joint.limits->width();
            if (joint.type == JointType::Prismatic)
            {
                const double d = q[displacementVariable_[j]] - mid;
                q[system_.variableIndex(joint.name + ".s")] = std::sqrt(std::max(0.0, half * half - d * d));
            }
            else
            {
                const double theta = coordinateValue(coordinateIndex(joint.name), q);
                q[system_.variableIndex(joint.name + ".t")] =
                    std::sqrt(std::max(0.0, std::cos(theta - mid) - std::cos(half)));
            }
        }
        return q;
    }
}
