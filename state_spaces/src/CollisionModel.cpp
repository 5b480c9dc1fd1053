#include "singularis/state_spaces/CollisionModel.h"

#include <algorithm>
#include <limits>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

namespace singularis::state_spaces
{
    struct CollisionModel::Object
    {
        std::unique_ptr<fcl::CollisionObjectd> object;
        int body = 0;  ///< link index, or links + obstacle index
        Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  ///< in the link frame
    };

    namespace
    {
        std::shared_ptr<fcl::CollisionGeometryd> fclShape(const mechanisms::Shape &s)
        {
            using Type = mechanisms::Shape::Type;
            switch (s.type)
            {
                case Type::Box:
                    return std::make_shared<fcl::Boxd>(s.size[0], s.size[1], s.size[2]);
                case Type::Cylinder:
                    return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
                case Type::Capsule:
                    return std::make_shared<fcl::Capsuled>(s.radius, s.length);
                case Type::Mesh:
                {
                    // OBBRSS: FCL's bounding volume for both collision and distance with meshes.
                    auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
                    model->beginModel(static_cast<int>(s.mesh->triangles.size()), static_cast<int>(s.mesh->vertices.size()));
                    std::vector<fcl::Triangle> triangles;
                    triangles.reserve(s.mesh->triangles.size());
                    for (const Eigen::Vector3i &t : s.mesh->triangles)
                        triangles.emplace_back(t[0], t[1], t[2]);
                    model->addSubModel(s.mesh->vertices, triangles);
                    model->endModel();
                    return model;
                }
                case Type::Sphere:
                    break;
            }
            return std::make_shared<fcl::Sphered>(s.radius);
        }

        /** Scratch of one broadphase query, passed to FCL's callbacks. */
        struct Query
        {
            const mechanisms::MechanismGeometry *geometry = nullptr;
            int links = 0;
            bool stopAtFirst = false;
            std::vector<std::pair<int, int>> pairs;
            double minDistance = std::numeric_limits<double>::infinity();
        };

        int bodyOf(fcl::CollisionObjectd *o)
        {
            return *static_cast<const int *>(o->getUserData());
        }

        /** The two bodies of a checked pair (a < b), or {-1, -1}. */
        std::pair<int, int> checkedPair(const Query &q, fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2)
        {
            const int a = std::min(bodyOf(o1), bodyOf(o2)), b = std::max(bodyOf(o1), bodyOf(o2));
            if (a == b || a >= q.links || (b < q.links && q.geometry->ignores(a, b)))
                return {-1, -1};
            return {a, b};
        }

        bool collisionCallback(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *data)
        {
            auto &q = *static_cast<Query *>(data);
            const auto pair = checkedPair(q, o1, o2);
            if (pair.first < 0 || std::find(q.pairs.begin(), q.pairs.end(), pair) != q.pairs.end())
                return false;
            fcl::CollisionResultd result;
            if (fcl::collide(o1, o2, fcl::CollisionRequestd(), result) > 0)
                q.pairs.push_back(pair);
            return q.stopAtFirst && !q.pairs.empty();
        }

        bool distanceCallback(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *data, double &distance)
        {
            auto &q = *static_cast<Query *>(data);
            if (checkedPair(q, o1, o2).first < 0)
                return false;
            fcl::DistanceRequestd request;
            request.enable_signed_distance = true;
            fcl::DistanceResultd result;
            fcl::distance(o1, o2, request, result);
            q.minDistance = std::min(q.minDistance, result.min_distance);
            // The manager prunes pairs whose bounding boxes are farther apart than `distance`;
            // keep overlapping ones so that the deepest penetration is found.
            distance = std::max(q.minDistance, 0.0);
            return false;
        }
    }

    CollisionModel::CollisionModel(std::shared_ptr<const mechanisms::JointFormulation> formulation,
                                   const mechanisms::MechanismGeometry &geometry)
      : formulation_(std::move(formulation)), geometry_(geometry),
        manager_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>())
    {
        const mechanisms::Mechanism &m = formulation_->mechanism();
        bodies_ = m.links;
        geometry_.links.resize(m.links.size());
        auto add = [&](const mechanisms::Shape &shape, int body, const Eigen::Isometry3d &pose) {
            auto o = std::make_unique<Object>();
            o->body = body;
            o->local = shape.pose;
            o->object = std::make_unique<fcl::CollisionObjectd>(fclShape(shape), pose * shape.pose);
            o->object->setUserData(&o->body);
            objects_.push_back(std::move(o));
        };
        for (int l = 0; l < static_cast<int>(m.links.size()); ++l)
        {
            for (const mechanisms::Shape &shape : geometry_.links[l])
                add(shape, l, Eigen::Isometry3d::Identity());
            if (l > 0 && !geometry_.links[l].empty())
                movingLinks_.push_back(l);
        }
        for (const mechanisms::Obstacle &obstacle : geometry_.obstacles)
        {
            add(obstacle.shape, static_cast<int>(bodies_.size()), Eigen::Isometry3d::Identity());
            bodies_.push_back(obstacle.name);
        }
        std::vector<fcl::CollisionObjectd *> objects;
        for (auto &o : objects_)
        {
            o->object->computeAABB();
            objects.push_back(o->object.get());
        }
        manager_->registerObjects(objects);
        manager_->setup();
    }

    CollisionModel::~CollisionModel() = default;

    void CollisionModel::place(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        const int links = static_cast<int>(geometry_.links.size());
        poses_.resize(links, Eigen::Isometry3d::Identity());
        for (int l : movingLinks_)
            poses_[l] = formulation_->linkPose(l, q);
        for (const auto &o : objects_)
            if (o->body < links && o->body > 0)
            {
                o->object->setTransform(poses_[o->body] * o->local);
                o->object->computeAABB();
            }
        manager_->update();
    }

    bool CollisionModel::inCollision(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        place(q);
        Query query{&geometry_, static_cast<int>(geometry_.links.size()), true, {}, 0.0};
        manager_->collide(&query, &collisionCallback);
        return !query.pairs.empty();
    }

    CollisionReport CollisionModel::check(const Eigen::Ref<const Eigen::VectorXd> &q, bool distance) const
    {
        place(q);
        Query query{&geometry_, static_cast<int>(geometry_.links.size()), false, {}, 0.0};
        manager_->collide(&query, &collisionCallback);
        std::sort(query.pairs.begin(), query.pairs.end());
        CollisionReport report;
        for (const auto &[a, b] : query.pairs)
            report.collisions.emplace_back(bodies_[a], bodies_[b]);
        if (distance)
            report.minDistance = queryDistance();
        return report;
    }

    double CollisionModel::minDistance(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        place(q);
        return queryDistance();
    }

    double CollisionModel::queryDistance() const
    {
        Query query{&geometry_, static_cast<int>(geometry_.links.size()), false, {}, std::numeric_limits<double>::infinity()};
        manager_->distance(&query, &distanceCallback);
        return query.minDistance;
    }
}
