#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "Portrait.h"
#include "singularis/planners/Atlas.h"

namespace singularis::apps
{
    /** A plan projected on two coordinates, as `singularis plan --svg` draws it: the explored charts
        (Fig. 5.6, 6.8), the path, the start and the goal, and boxes of a singularity set. */
    struct PlanPlot
    {
        std::string title;
        std::string xName, yName;
        std::vector<std::vector<Eigen::Vector2d>> polygons;  ///< charts of a 2-D manifold: P_i's vertices in order
        std::vector<Eigen::Vector2d> centres;                ///< chart centres
        std::vector<Eigen::Vector2d> path;
        /** An axis of angles in (−π, π]: the path is broken where it wraps, not drawn across. */
        bool xPeriodic = false, yPeriodic = false;
        Eigen::Vector2d start = Eigen::Vector2d::Zero();
        Eigen::Vector2d goal = Eigen::Vector2d::Zero();
        std::vector<ProjectedBox> boxes;                     ///< drawn in red, clipped to the plane
    };

    /** The plotted extents [x0, x1] × [y0, y1], drawn in the 700 × 700 px frame at (60, 60). */
    struct PlotPlane
    {
        double x0, x1, y0, y1;
        double px(double x) const
        {
            return 60.0 + 700.0 * (x - x0) / (x1 - x0);
        }
        double py(double y) const
        {
            return 760.0 - 700.0 * (y - y0) / (y1 - y0);
        }
    };

    /** Adds every chart of `atlas` through `project`: its centre and, when the manifold is 2-D,
        the vertices of P_i sorted by angle about the centre. */
    void addAtlas(PlanPlot &plot, const planners::Atlas &atlas,
                  const std::function<Eigen::Vector2d(const Eigen::VectorXd &)> &project);

    /** The extents of the start, goal, path, chart centres and box centres, padded by 5%. */
    PlotPlane plotPlane(const PlanPlot &plot);

    /** The SVG document: frame, axis names with their extents, title, boxes, `overlay` (markup in
        `plane`'s pixels, e.g. a sampled singularity locus), chart polygons and centres, the path
        as one polyline, start (green) and goal (orange). */
    std::string planPlotSvg(const PlanPlot &plot, const PlotPlane &plane, const std::string &overlay = {});
}
