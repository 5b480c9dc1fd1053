#include "singularis/mechanisms/SingularPoints.h"

#include <algorithm>
#include <stdexcept>

#include "singularis/mechanisms/Kinematics.h"
#include "singularis/mechanisms/SingularityClassification.h"

namespace singularis::mechanisms
{
    namespace
    {
        bool extended(const BoxCluster &cluster, const std::vector<solver::SolutionBox> &boxes, double span)
        {
            double widestBox = 0.0, widestHull = 0.0;
            for (std::size_t d = 0; d < cluster.hull.size(); ++d)
            {
                widestHull = std::max(widestHull, cluster.hull[d].width());
                for (const int b : cluster.boxes)
                    widestBox = std::max(widestBox, boxes[b].box[d].width());
            }
            return widestHull > span * widestBox;
        }

        SingularPoint refine(const Formulation &formulation, const SingularitySystem &s, const solver::Box &box,
                             const SingularPointsOptions &options)
        {
            SingularPoint p;
            const std::size_t nx = s.system.numVariables();
            p.x.resize(static_cast<Eigen::Index>(nx));
            for (std::size_t i = 0; i < nx; ++i)
                p.x[static_cast<Eigen::Index>(i)] = box[i].mid();
            const solver::NewtonResult onSet = solver::newtonSolve(s.system, p.x, options.newton);
            p.systemResidual = onSet.residual;
            p.q = p.x.head(s.configurationVariables);
            const solver::NewtonResult onC = solver::newtonSolve(s.configuration, p.q, options.newton);
            p.residual = onC.residual;
            p.converged = onSet.converged && onC.converged;

            const VelocityAnalysis v = analyseVelocity(formulation, p.q);
            if (v.hasLy)
            {
                p.sigmaMinLy = v.sigmaMinLy;
                p.detLy = v.detLy;
            }
            if (v.hasLz)
            {
                p.sigmaMinLz = v.sigmaMinLz;
                p.detLz = v.detLz;
            }
            p.types = classifyConfiguration(formulation, p.q, options.classificationTolerance);
            return p;
        }
    }

    SingularPoints singularPoints(const Formulation &formulation, const SingularitySystem &system,
                                  const solver::BoxSet &boxes, const SingularPointsOptions &options)
    {
        const std::vector<std::string> names = system.system.variableNames();
        if (boxes.variables != names)
            throw std::invalid_argument("the boxes are not over the variables of the " + toString(system.set) +
                                        " singularity system");
        for (const auto &b : boxes.boxes)
            if (b.box.size() != names.size())
                throw std::invalid_argument("a box has " + std::to_string(b.box.size()) + " intervals, expected " +
                                            std::to_string(names.size()));

        SingularPoints result;
        result.clusters = clusterBoxes(boxes.boxes, system.configurationVariables, options.clusterTolerance);
        for (std::size_t c = 0; c < result.clusters.size() && result.points.size() < options.maxPoints; ++c)
        {
            const BoxCluster &cluster = result.clusters[c];
            SingularPoint p = refine(formulation, system, boxes.boxes[cluster.centralBox].box, options);
            p.cluster = static_cast<int>(c);
            p.box = cluster.centralBox;
            p.representative = true;
            result.points.push_back(std::move(p));
        }
        for (std::size_t c = 0; c < result.clusters.size() && result.points.size() < options.maxPoints; ++c)
        {
            const BoxCluster &cluster = result.clusters[c];
            if (!extended(cluster, boxes.boxes, options.isolatedSpan))
                continue;
            for (const int b : cluster.boxes)
            {
                if (result.points.size() >= options.maxPoints)
                    break;
                if (b == cluster.centralBox)
                    continue;
                SingularPoint p = refine(formulation, system, boxes.boxes[b].box, options);
                p.cluster = static_cast<int>(c);
                p.box = b;
                result.points.push_back(std::move(p));
            }
        }
        return result;
    }
}
