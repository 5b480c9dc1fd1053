#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "singularis/mechanisms/Geometry.h"
#include "singularis/mechanisms/JointFormulation.h"

namespace fcl
{
    template <typename S>
    class CollisionObject;
    template <typename S>
    class DynamicAABBTreeCollisionManager;
}

namespace singularis::state_spaces
{
    /** What a collision query found (FCL's request/result habit). */
    struct CollisionReport
    {
        /** Colliding bodies (links, obstacles) by name, each pair once, in body order. */
        std::vector<std::pair<std::string, std::string>> collisions;
        /** Smallest signed distance between checked bodies: negative (a penetration depth) when
            they collide; +inf without checked pairs. Only when requested. */
        double minDistance = 0.0;
    };

    /** The solids of a mechanism and its obstacles as FCL 0.7 objects, placed at a configuration q.

        Link l's shapes are placed at linkPose(l, q) · pose (JointFormulation, F_1 coordinates);
        obstacles are fixed. Queries go through one DynamicAABBTreeCollisionManager holding every
        object; pairs of the same body, of two obstacles, and the ignored link pairs (adjacent or
        allowed) are skipped. Queries move the objects: not thread-safe, use one model per thread. */
    class CollisionModel
    {
    public:
        CollisionModel(std::shared_ptr<const mechanisms::JointFormulation> formulation,
                       const mechanisms::MechanismGeometry &geometry);
        ~CollisionModel();
        CollisionModel(const CollisionModel &) = delete;
        CollisionModel &operator=(const CollisionModel &) = delete;

        /** True when two checked bodies intersect at q (stops at the first contact). */
        bool inCollision(const Eigen::Ref<const Eigen::VectorXd> &q) const;

        /** Every colliding pair at q and, when `distance`, the smallest signed distance. */
        CollisionReport check(const Eigen::Ref<const Eigen::VectorXd> &q, bool distance) const;

        /** The smallest signed distance between checked bodies at q. */
        double minDistance(const Eigen::Ref<const Eigen::VectorXd> &q) const;

        /** Link names, then obstacle names. */
        const std::vector<std::string> &bodyNames() const
        {
            return bodies_;
        }

    private:
        struct Object;
        void place(const Eigen::Ref<const Eigen::VectorXd> &q) const;
        double queryDistance() const;  ///< at the placed configuration

        std::shared_ptr<const mechanisms::JointFormulation> formulation_;
        mechanisms::MechanismGeometry geometry_;
        std::vector<std::string> bodies_;
        std::vector<std::unique_ptr<Object>> objects_;
        std::vector<int> movingLinks_;  ///< links with shapes
        mutable std::vector<Eigen::Isometry3d> poses_;  ///< per link, reused by place()
        std::unique_ptr<fcl::DynamicAABBTreeCollisionManager<double>> manager_;
    };
}
