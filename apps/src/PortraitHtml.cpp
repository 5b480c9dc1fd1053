#include "PortraitHtml.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace singularis::apps
{
    namespace
    {
        /** A number with 6 significant digits, to keep the embedded data compact. */
        double compact(double v)
        {
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%.6g", v);
            return std::strtod(buffer, nullptr);
        }

        // The viewer: orthographic projection of the unit cube [-1, 1]^3 onto which each axis
        // extent is mapped; yaw/pitch from mouse drags.
        const char *kViewer = R"JS(
const canvas = document.getElementById('view');
const ctx = canvas.getContext('2d');
let yaw = -0.6, pitch = 0.45, zoom = 1.0, edges = null, drag = null;
const total = data.layers.reduce((n, l) => n + l.boxes.length / 6, 0);
edges = total <= 20000;
function unit(v, a) { const r = data.axes[a]; return 2 * (v - r.lo) / (r.hi - r.lo) - 1; }
function resize() { canvas.width = window.innerWidth; canvas.height = window.innerHeight - 40; draw(); }
function project(p) {
  const cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch), sp = Math.sin(pitch);
  const x = cy * p[0] + sy * p[1];
  const y0 = -sy * p[0] + cy * p[1];
  const y = cp * p[2] - sp * y0;
  const s = 0.33 * Math.min(canvas.width, canvas.height) * zoom;
  return [canvas.width / 2 + s * x, canvas.height / 2 - s * y];
}
function line(a, b) { const p = project(a), q = project(b); ctx.moveTo(p[0], p[1]); ctx.lineTo(q[0], q[1]); }
function cubeEdges(lo, hi) {
  const c = [];
  for (let i = 0; i < 8; ++i) c.push([(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]]);
  const e = [[0,1],[2,3],[4,5],[6,7],[0,2],[1,3],[4,6],[5,7],[0,4],[1,5],[2,6],[3,7]];
  for (const [i, j] of e) line(c[i], c[j]);
}
function text(s, p) { const q = project(p); ctx.fillText(s, q[0], q[1]); }
function draw() {
  ctx.fillStyle = 'white'; ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.strokeStyle = '#999'; ctx.lineWidth = 1; ctx.beginPath(); cubeEdges([-1,-1,-1], [1,1,1]); ctx.stroke();
  for (const layer of data.layers) {
    const b = layer.boxes;
    ctx.strokeStyle = layer.colour; ctx.fillStyle = layer.colour; ctx.globalAlpha = 0.7; ctx.lineWidth = 0.6;
    if (edges) ctx.beginPath();
    for (let i = 0; i < b.length; i += 6) {
      const lo = [unit(b[i], 0), unit(b[i + 2], 1), unit(b[i + 4], 2)];
      const hi = [unit(b[i + 1], 0), unit(b[i + 3], 1), unit(b[i + 5], 2)];
      if (edges) cubeEdges(lo, hi);
      else { const p = project([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2]); ctx.fillRect(p[0] - 1, p[1] - 1, 2, 2); }
    }
    if (edges) ctx.stroke();
  }
  ctx.globalAlpha = 1; ctx.fillStyle = 'black'; ctx.font = '13px sans-serif';
  const a = data.axes;
  text(a[0].name, [1.15, -1, -1]); text(a[1].name, [-1, 1.15, -1]); text(a[2].name, [-1, -1, 1.15]);
  ctx.font = '10px sans-serif';
  text(String(a[0].lo), [-1, -1.1, -1]); text(String(a[0].hi), [1, -1.1, -1]);
  text(String(a[1].lo), [-1.1, -1, -1]); text(String(a[1].hi), [-1.1, 1, -1]);
  text(String(a[2].lo), [-1.1, -1.1, -1]); text(String(a[2].hi), [-1.1, -1.1, 1]);
  let y = 20;
  ctx.font = '13px sans-serif';
  for (const layer of data.layers) {
    ctx.fillStyle = layer.colour; ctx.fillRect(10, y - 10, 12, 12);
    ctx.fillStyle = 'black'; ctx.fillText(layer.label, 28, y); y += 18;
  }
}
canvas.addEventListener('mousedown', e => { drag = [e.clientX, e.clientY]; });
window.addEventListener('mouseup', () => { drag = null; });
window.addEventListener('mousemove', e => {
  if (!drag) return;
  yaw += 0.01 * (e.clientX - drag[0]);
  pitch = Math.max(-1.57, Math.min(1.57, pitch + 0.01 * (e.clientY - drag[1])));
  drag = [e.clientX, e.clientY]; draw();
});
canvas.addEventListener('wheel', e => { e.preventDefault(); zoom *= e.deltaY < 0 ? 1.1 : 1 / 1.1; draw(); }, {passive: false});
window.addEventListener('keydown', e => { if (e.key === 'e' || e.key === 'E') { edges = !edges; draw(); } });
window.addEventListener('resize', resize);
resize();
)JS";

        std::string escapeHtml(const std::string &text)
        {
            std::string out;
            for (const char c : text)
                out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
            return out;
        }
    }

    std::string portraitHtml(const Portrait &portrait)
    {
        if (portrait.axes.size() != 3)
            throw std::invalid_argument("the 3-D viewer needs 3 axes");
        nlohmann::json data;
        data["title"] = portrait.title;
        for (const PortraitAxis &axis : portrait.axes)
            data["axes"].push_back({{"name", axis.name}, {"lo", compact(axis.range.lo)}, {"hi", compact(axis.range.hi)}});
        data["layers"] = nlohmann::json::array();
        for (const PortraitLayer &layer : portrait.layers)
        {
            std::vector<double> flat;
            flat.reserve(layer.boxes.size() * 6);
            for (const ProjectedBox &box : layer.boxes)
                for (int a = 0; a < 3; ++a)
                {
                    flat.push_back(compact(box[a].lo));
                    flat.push_back(compact(box[a].hi));
                }
            data["layers"].push_back({{"label", layer.label}, {"colour", layer.colour}, {"boxes", flat}});
        }
        // "</" inside the JSON could close the script element.
        std::string json = data.dump();
        for (std::size_t i = json.find("</"); i != std::string::npos; i = json.find("</", i + 2))
            json.replace(i, 2, "<\\/");
        std::ostringstream html;
        html << "<!DOCTYPE html>\n<html>\n<head>\n<meta charset=\"utf-8\">\n<title>" << escapeHtml(portrait.title)
             << "</title>\n<style>body{margin:0;font-family:sans-serif}#help{height:40px;line-height:40px;padding:0 10px;"
                "background:#eee}canvas{display:block}</style>\n</head>\n<body>\n<div id=\"help\">"
             << escapeHtml(portrait.title)
             << " &mdash; drag to rotate, wheel to zoom, E: box edges / centres</div>\n<canvas id=\"view\"></canvas>\n"
                "<script>\nconst data = "
             << json << ";\n" << kViewer << "</script>\n</body>\n</html>\n";
        return html.str();
    }
}
