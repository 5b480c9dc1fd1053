// An independent FCL model of the solids of three-rrr-obstacle.yaml, placed from the named
// coordinates (joint angles and platform pose) by plane trigonometry, not by the formulation's
// link poses. `layered`: the file's layers (distal links at z = 0.1, 0.2, 0.3, the platform at
// 0.4); otherwise every solid in the plane z = 0.
#pragma once

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <fcl/fcl.h>

#include "singularis/mechanisms/Formulation.h"

namespace singularis::test
{
    /** Every named coordinate (joints and outputs) at q. */
    inline std::map<std::string, double> namedCoordinates(const mechanisms::Formulation &f, const Eigen::VectorXd &q)
    {
        std::map<std::string, double> c = f.coordinateValues(q, false);
        for (const auto &[name, value] : f.coordinateValues(q, true))
            c[name] = value;
        return c;
    }

    struct ThreeRrrSolids
    {
        static constexpr double side = 2.35, prox = 1.0, dist = 1.35, plat = 1.2, thick = 0.03;

        /** Colliding checked pairs ("L2-L6", "L8-post", ...) and the smallest signed distance. */
        struct Result
        {
            std::vector<std::string> collisions;
            double minDistance = 1e300;
        };

        Result check(const std::map<std::string, double> &c) const
        {
            struct Body
            {
                std::string name;
                std::shared_ptr<fcl::CollisionGeometryd> shape;
                fcl::Transform3d pose;
            };
            const double base[3][2] = {{0, 0}, {side, 0}, {side / 2, side / 2 * std::sqrt(3.0)}};
            std::vector<Body> bodies;
            auto segment = [&](const std::string &name, double x, double y, double angle, double length, double z) {
                fcl::Transform3d t = fcl::Transform3d::Identity();
                t.translation() = fcl::Vector3d(x + std::cos(angle) * length / 2, y + std::sin(angle) * length / 2, layered ? z : 0.0);
                t.linear() = (fcl::AngleAxisd(angle, fcl::Vector3d::UnitZ()) * fcl::AngleAxisd(M_PI / 2, fcl::Vector3d::UnitY()))
                                 .toRotationMatrix();
                bodies.push_back({name, std::make_shared<fcl::Capsuled>(thick, length), t});
            };
            for (int i = 0; i < 3; ++i)
            {
                const double a = c.at("J" + std::to_string(i + 1)), b = a + c.at("J" + std::to_string(i + 4));
                segment("L" + std::to_string(i + 2), base[i][0], base[i][1], a, prox, 0.0);
                segment("L" + std::to_string(i + 5), base[i][0] + prox * std::cos(a), base[i][1] + prox * std::sin(a), b, dist,
                        0.1 * (i + 1));
            }
            const double th = c.at("out.theta");
            fcl::Transform3d disc = fcl::Transform3d::Identity();
            const double cx = plat / 2, cy = plat / (2 * std::sqrt(3.0));
            disc.translation() = fcl::Vector3d(c.at("out.x") + std::cos(th) * cx - std::sin(th) * cy,
                                               c.at("out.y") + std::sin(th) * cx + std::cos(th) * cy, layered ? 0.4 : 0.0);
            bodies.push_back({"L8", std::make_shared<fcl::Cylinderd>(0.3, 0.05), disc});
            fcl::Transform3d post = fcl::Transform3d::Identity();
            post.translation() = postCentre;
            bodies.push_back({"post", std::make_shared<fcl::Cylinderd>(postRadius, 1.0), post});
            // Adjacent pairs (sharing a joint) are not checked.
            const std::vector<std::pair<std::string, std::string>> adjacent = {
                {"L2", "L5"}, {"L3", "L6"}, {"L4", "L7"}, {"L5", "L8"}, {"L6", "L8"}, {"L7", "L8"}};
            Result r;
            for (std::size_t i = 0; i < bodies.size(); ++i)
                for (std::size_t j = i + 1; j < bodies.size(); ++j)
                {
                    bool skip = false;
                    for (const auto &[a, b] : adjacent)
                        skip = skip || (bodies[i].name == a && bodies[j].name == b);
                    if (skip)
                        continue;
                    fcl::CollisionObjectd o1(bodies[i].shape, bodies[i].pose), o2(bodies[j].shape, bodies[j].pose);
                    fcl::CollisionResultd result;
                    if (fcl::collide(&o1, &o2, fcl::CollisionRequestd(), result) > 0)
                        r.collisions.push_back(bodies[i].name + "-" + bodies[j].name);
                    fcl::DistanceRequestd request;
                    request.enable_signed_distance = true;
                    fcl::DistanceResultd distance;
                    fcl::distance(&o1, &o2, request, distance);
                    r.minDistance = std::min(r.minDistance, distance.min_distance);
                }
            return r;
        }

        bool layered = true;
        fcl::Vector3d postCentre{1.298, 2.348, 0.0};
        double postRadius = 0.08;
    };
}
