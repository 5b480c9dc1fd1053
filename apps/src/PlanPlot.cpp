#include "PlanPlot.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace singularis::apps
{
    void addAtlas(PlanPlot &plot, const planners::Atlas &atlas,
                  const std::function<Eigen::Vector2d(const Eigen::VectorXd &)> &project)
    {
        for (std::size_t i = 0; i < atlas.chartCount(); ++i)
        {
            const planners::Chart &chart = atlas.chart(static_cast<int>(i));
            plot.centres.push_back(project(chart.centre()));
            if (chart.basis().cols() != 2)
                continue;
            std::vector<Eigen::VectorXd> vertices;
            for (std::size_t v = 0; v < chart.domain().vertexCount(); ++v)
                vertices.push_back(chart.domain().vertex(v));
            std::sort(vertices.begin(), vertices.end(), [](const Eigen::VectorXd &a, const Eigen::VectorXd &b) {
                return std::atan2(a[1], a[0]) < std::atan2(b[1], b[0]);
            });
            std::vector<Eigen::Vector2d> polygon;
            for (const auto &s : vertices)
                polygon.push_back(project(chart.tangentPoint(s)));
            plot.polygons.push_back(std::move(polygon));
        }
    }

    PlotPlane plotPlane(const PlanPlot &plot)
    {
        Eigen::Vector2d lo = plot.start.cwiseMin(plot.goal), hi = plot.start.cwiseMax(plot.goal);
        auto include = [&](const Eigen::Vector2d &p) {
            if (p.allFinite())
            {
                lo = lo.cwiseMin(p);
                hi = hi.cwiseMax(p);
            }
        };
        for (const auto *set : {&plot.centres, &plot.path})
            for (const auto &p : *set)
                include(p);
        for (const ProjectedBox &b : plot.boxes)
            include(Eigen::Vector2d(b[0].mid(), b[1].mid()));
        const Eigen::Vector2d pad = 0.05 * (hi - lo).cwiseMax(Eigen::Vector2d(1e-3, 1e-3));
        lo -= pad;
        hi += pad;
        return PlotPlane{lo[0], hi[0], lo[1], hi[1]};
    }

    std::string planPlotSvg(const PlanPlot &plot, const PlotPlane &plane, const std::string &overlay)
    {
        std::ostringstream svg;
        svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"820\" height=\"820\" viewBox=\"0 0 820 820\">\n"
            << "<rect width=\"820\" height=\"820\" fill=\"white\"/>\n"
            << "<rect x=\"60\" y=\"60\" width=\"700\" height=\"700\" fill=\"none\" stroke=\"black\"/>\n";
        svg << "<text x=\"410\" y=\"800\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"16\">"
            << plot.xName << " [" << plane.x0 << ", " << plane.x1 << "]</text>\n"
            << "<text x=\"20\" y=\"410\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"16\" "
               "transform=\"rotate(-90 20 410)\">"
            << plot.yName << " [" << plane.y0 << ", " << plane.y1 << "]</text>\n"
            << "<text x=\"60\" y=\"40\" font-family=\"sans-serif\" font-size=\"16\">" << plot.title << "</text>\n";
        if (!plot.boxes.empty())
        {
            svg << "<g fill=\"#d62728\">\n";
            for (const ProjectedBox &b : plot.boxes)
            {
                if (b[0].hi < plane.x0 || b[0].lo > plane.x1 || b[1].hi < plane.y0 || b[1].lo > plane.y1)
                    continue;
                // At least 1.5 px a side, so that boxes thin in one direction stay visible.
                double x0 = plane.px(std::max(b[0].lo, plane.x0)), x1 = plane.px(std::min(b[0].hi, plane.x1));
                double y0 = plane.py(std::min(b[1].hi, plane.y1)), y1 = plane.py(std::max(b[1].lo, plane.y0));
                const double grow[2] = {std::max(0.0, 1.5 - (x1 - x0)) / 2, std::max(0.0, 1.5 - (y1 - y0)) / 2};
                x0 -= grow[0];
                x1 += grow[0];
                y0 -= grow[1];
                y1 += grow[1];
                svg << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << x1 - x0 << "\" height=\"" << y1 - y0
                    << "\"/>\n";
            }
            svg << "</g>\n";
        }
        svg << overlay;
        svg << "<g fill=\"#c6dbef\" fill-opacity=\"0.5\" stroke=\"#6baed6\" stroke-width=\"0.5\">\n";
        for (const auto &polygon : plot.polygons)
        {
            svg << "<polygon points=\"";
            for (const auto &p : polygon)
                svg << plane.px(p[0]) << "," << plane.py(p[1]) << " ";
            svg << "\"/>\n";
        }
        svg << "</g>\n<g fill=\"#08519c\">\n";
        for (const auto &c : plot.centres)
            svg << "<circle cx=\"" << plane.px(c[0]) << "\" cy=\"" << plane.py(c[1]) << "\" r=\"1.5\"/>\n";
        svg << "</g>\n";
        const auto wraps = [&plot](const Eigen::Vector2d &a, const Eigen::Vector2d &b) {
            return (plot.xPeriodic && std::abs(b[0] - a[0]) > M_PI) || (plot.yPeriodic && std::abs(b[1] - a[1]) > M_PI);
        };
        for (std::size_t first = 0; first < plot.path.size();)
        {
            std::size_t last = first + 1;
            while (last < plot.path.size() && !wraps(plot.path[last - 1], plot.path[last]))
                ++last;
            svg << "<polyline fill=\"none\" stroke=\"black\" stroke-width=\"2.5\" points=\"";
            for (std::size_t k = first; k < last; ++k)
                svg << plane.px(plot.path[k][0]) << "," << plane.py(plot.path[k][1]) << " ";
            svg << "\"/>\n";
            first = last;
        }
        svg << "<circle cx=\"" << plane.px(plot.start[0]) << "\" cy=\"" << plane.py(plot.start[1])
            << "\" r=\"6\" fill=\"#2ca02c\"/>\n"
            << "<circle cx=\"" << plane.px(plot.goal[0]) << "\" cy=\"" << plane.py(plot.goal[1])
            << "\" r=\"6\" fill=\"#ff7f0e\"/>\n"
            << "</svg>\n";
        return svg.str();
    }
}
