#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "singularis/solver/Interval.h"

namespace singularis::mechanisms
{
    /** Lower pairs of Sect. 3.2.1. */
    enum class JointType
    {
        Revolute,
        Prismatic,
        Spherical,
        Universal
    };

    const char *toString(JointType type);

    /** A joint between two links, with its geometry given in each link's frame.

        `axisFirst` is the revolute/prismatic axis (or the first universal axis) in the first link;
        `axisSecond` the revolute axis (or the second universal axis) in the second link. Axes are
        unit vectors; planar mechanisms use z = 0 for points and the z axis for revolutes. */
    struct Joint
    {
        std::string name;
        JointType type = JointType::Revolute;
        int first = 0;
        int second = 0;
        Eigen::Vector3d atFirst = Eigen::Vector3d::Zero();
        Eigen::Vector3d atSecond = Eigen::Vector3d::Zero();
        Eigen::Vector3d axisFirst = Eigen::Vector3d::UnitZ();
        Eigen::Vector3d axisSecond = Eigen::Vector3d::UnitZ();
        bool actuated = false;
        std::optional<solver::Interval> limits;

        /** Number of one-DOF joints it counts as (R, P: 1; U: 2; S: 3), Sect. 3.2.2. */
        int degreesOfFreedom() const;
    };

    /** The task coordinates: a point of a link, or the pose of a link's frame. */
    struct Output
    {
        enum class Type
        {
            None,
            Point,
            Pose
        };
        Type type = Type::None;
        int link = 0;
        Eigen::Vector3d at = Eigen::Vector3d::Zero();
    };

    /** A lower-pair mechanism in joint form: links (the first is the ground) and joints. */
    struct Mechanism
    {
        std::string name;
        bool planar = true;
        std::vector<std::string> links;
        std::vector<Joint> joints;
        Output output;

        int linkIndex(const std::string &name) const;

        /** Grübler–Kutzbach mobility: 3(n_b − 1) − Σ(3 − f_i) (planar) or 6(n_b − 1) − Σ(6 − f_i). */
        int grueblerMobility() const;

        /** Dimension of the output velocity m_u (2 or 3 for a point, 3 or 6 for a pose). */
        int outputDimension() const;

        int actuatedCount() const;
    };
}
