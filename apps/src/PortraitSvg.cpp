#include "PortraitSvg.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace singularis::apps
{
    namespace
    {
        constexpr double kPanel = 400.0;   // plot area side, px
        constexpr double kLeft = 80.0;     // room for tick labels and the vertical axis name
        constexpr double kGap = 40.0;
        constexpr double kTop = 50.0;
        constexpr double kBottom = 60.0;
        constexpr double kLegend = 170.0;
        constexpr double kMinimumSize = 1.5;

        std::string escape(const std::string &text)
        {
            std::string out;
            for (const char c : text)
                switch (c)
                {
                    case '<':
                        out += "&lt;";
                        break;
                    case '>':
                        out += "&gt;";
                        break;
                    case '&':
                        out += "&amp;";
                        break;
                    case '"':
                        out += "&quot;";
                        break;
                    default:
                        out += c;
                }
            return out;
        }

        std::string px(double v)
        {
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%.2f", v);
            return buffer;
        }

        std::string label(double v)
        {
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%.6g", std::abs(v) < 1e-12 ? 0.0 : v);
            return buffer;
        }

        /** Round tick values (1, 2, 5 · 10^k) covering [lo, hi] with about six ticks. */
        std::vector<double> ticks(const solver::Interval &r)
        {
            const double raw = (r.hi - r.lo) / 6.0;
            const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
            const double n = raw / magnitude;
            const double step = (n < 1.5 ? 1.0 : n < 3.0 ? 2.0 : n < 7.0 ? 5.0 : 10.0) * magnitude;
            std::vector<double> t;
            for (double v = std::ceil(r.lo / step - 1e-9) * step; v <= r.hi + 1e-9 * step; v += step)
                t.push_back(v);
            return t;
        }

        /** One plot of axes (a, b) with its top-left corner of the plot area at (x0, y0). */
        void panel(std::ostringstream &svg, const Portrait &p, int a, int b, double x0, double y0, int id)
        {
            const solver::Interval &ra = p.axes[a].range, &rb = p.axes[b].range;
            auto X = [&](double v) { return x0 + (v - ra.lo) / (ra.hi - ra.lo) * kPanel; };
            auto Y = [&](double v) { return y0 + kPanel - (v - rb.lo) / (rb.hi - rb.lo) * kPanel; };
            svg << "<g class=\"panel\">\n<clipPath id=\"clip" << id << "\"><rect x=\"" << px(x0) << "\" y=\"" << px(y0)
                << "\" width=\"" << px(kPanel) << "\" height=\"" << px(kPanel) << "\"/></clipPath>\n";
            svg << "<g clip-path=\"url(#clip" << id << ")\">\n";
            for (const PortraitLayer &layer : p.layers)
            {
                svg << "<g class=\"boxes\" fill=\"" << layer.colour << "\" fill-opacity=\"0.6\" stroke=\"" << layer.colour
                    << "\" stroke-width=\"0.3\">\n";
                for (const ProjectedBox &box : layer.boxes)
                {
                    double left = X(box[a].lo), right = X(box[a].hi), top = Y(box[b].hi), bottom = Y(box[b].lo);
                    if (right - left < kMinimumSize)
                    {
                        const double c = 0.5 * (left + right);
                        left = c - kMinimumSize / 2;
                        right = c + kMinimumSize / 2;
                    }
                    if (bottom - top < kMinimumSize)
                    {
                        const double c = 0.5 * (top + bottom);
                        top = c - kMinimumSize / 2;
                        bottom = c + kMinimumSize / 2;
                    }
                    svg << "<rect x=\"" << px(left) << "\" y=\"" << px(top) << "\" width=\"" << px(right - left)
                        << "\" height=\"" << px(bottom - top) << "\"/>\n";
                }
                svg << "</g>\n";
            }
            svg << "</g>\n";
            svg << "<rect class=\"frame\" x=\"" << px(x0) << "\" y=\"" << px(y0) << "\" width=\"" << px(kPanel)
                << "\" height=\"" << px(kPanel) << "\" fill=\"none\" stroke=\"black\"/>\n";
            for (const double t : ticks(ra))
                svg << "<line x1=\"" << px(X(t)) << "\" y1=\"" << px(y0 + kPanel) << "\" x2=\"" << px(X(t)) << "\" y2=\""
                    << px(y0 + kPanel + 5) << "\" stroke=\"black\"/>\n<text x=\"" << px(X(t)) << "\" y=\""
                    << px(y0 + kPanel + 18) << "\" text-anchor=\"middle\">" << label(t) << "</text>\n";
            for (const double t : ticks(rb))
                svg << "<line x1=\"" << px(x0 - 5) << "\" y1=\"" << px(Y(t)) << "\" x2=\"" << px(x0) << "\" y2=\""
                    << px(Y(t)) << "\" stroke=\"black\"/>\n<text x=\"" << px(x0 - 8) << "\" y=\"" << px(Y(t) + 4)
                    << "\" text-anchor=\"end\">" << label(t) << "</text>\n";
            svg << "<text class=\"axis-label\" x=\"" << px(x0 + kPanel / 2) << "\" y=\"" << px(y0 + kPanel + 40)
                << "\" text-anchor=\"middle\" font-size=\"14\">" << escape(p.axes[a].name) << "</text>\n";
            svg << "<text class=\"axis-label\" x=\"" << px(x0 - 60) << "\" y=\"" << px(y0 + kPanel / 2)
                << "\" text-anchor=\"middle\" font-size=\"14\" transform=\"rotate(-90 " << px(x0 - 60) << " "
                << px(y0 + kPanel / 2) << ")\">" << escape(p.axes[b].name) << "</text>\n</g>\n";
        }
    }

    std::string portraitSvg(const Portrait &portrait)
    {
        const std::size_t n = portrait.axes.size();
        if (n != 2 && n != 3)
            throw std::invalid_argument("a portrait needs 2 or 3 axes");
        const std::vector<std::pair<int, int>> views =
            n == 2 ? std::vector<std::pair<int, int>>{{0, 1}} : std::vector<std::pair<int, int>>{{0, 1}, {0, 2}, {1, 2}};
        const double width = kLeft + views.size() * (kPanel + kLeft) - kLeft + kGap + kLegend;
        const double height = kTop + kPanel + kBottom;
        std::ostringstream svg;
        svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(width)
            << "\" height=\"" << px(height) << "\" viewBox=\"0 0 " << px(width) << " " << px(height)
            << "\" font-family=\"sans-serif\" font-size=\"11\">\n<title>" << escape(portrait.title) << "</title>\n"
            << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"" << px(kLeft) << "\" y=\"25\" font-size=\"15\">"
            << escape(portrait.title) << "</text>\n";
        for (std::size_t v = 0; v < views.size(); ++v)
            panel(svg, portrait, views[v].first, views[v].second, kLeft + v * (kPanel + kLeft), kTop, static_cast<int>(v));
        const double legendX = kLeft + views.size() * (kPanel + kLeft) - kLeft + kGap;
        svg << "<g class=\"legend\">\n";
        for (std::size_t i = 0; i < portrait.layers.size(); ++i)
        {
            const PortraitLayer &layer = portrait.layers[i];
            const double y = kTop + 20.0 * i;
            svg << "<rect x=\"" << px(legendX) << "\" y=\"" << px(y) << "\" width=\"14\" height=\"14\" fill=\"" << layer.colour
                << "\"/>\n<text x=\"" << px(legendX + 20) << "\" y=\"" << px(y + 11) << "\">" << escape(layer.label)
                << "</text>\n";
        }
        svg << "</g>\n</svg>\n";
        return svg.str();
    }
}
