// The network picture: two orthographic projections of the solved case side by side.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "apps/sinew/svg_labels.hpp"
#include "apps/sinew/svg_picture.hpp"

namespace sinew::cli::svg {
namespace {

using V3 = ir::Vec3;
struct P2 {
  double x = 0, y = 0;
};

V3 add(V3 a, V3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 sub(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 scale(V3 a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }

// A view maps a 3-D point (mm) to the picture plane (mm, y down as in SVG). The dorsal view
// lays `along` (a direction in the x-z plane) horizontally, radial (+y) up: looking down z
// when `along` is x, and face on to a flexed finger when it is the bones' main direction.
enum class View { dorsal, lateral };
P2 project(View v, const V3& along, const V3& p) {
  if (v == View::dorsal) return {dot(p, along), -p[1]};
  return {p[0], -p[2]};  // looking from the radial side: dorsal (+z) up
}

// The main direction of the nodes in the x-z plane (principal axis of their spread), pointing
// to +x; x itself when it is within 5 deg or the spread has no main direction.
V3 dorsal_along(const runtime::CaseResult& r) {
  double n = 0, mx = 0, mz = 0;
  for (const auto& node : r.nodes) mx += node.position[0], mz += node.position[2], ++n;
  if (n < 2) return {1, 0, 0};
  mx /= n, mz /= n;
  double sxx = 0, szz = 0, sxz = 0;
  for (const auto& node : r.nodes) {
    double dx = node.position[0] - mx, dz = node.position[2] - mz;
    sxx += dx * dx, szz += dz * dz, sxz += dx * dz;
  }
  double gap = std::hypot(sxx - szz, 2 * sxz);  // eigenvalue difference of the 2x2 spread
  double angle = 0.5 * std::atan2(2 * sxz, sxx - szz);
  if (gap < 0.25 * (sxx + szz) || std::abs(angle) < 5 * std::acos(-1.0) / 180) return {1, 0, 0};
  return {std::cos(angle), 0, std::sin(angle)};
}

// The centre and axis of a surface at equilibrium (anchored surfaces follow their nodes).
void surface_frame(const ir::Model& m, const runtime::CaseResult& r, const ir::Surface& s,
                   V3& centre, V3& axis, double& half_length) {
  centre = s.center;
  axis = s.axis;
  half_length = 3 * s.radius;
  if (s.anchor_a) centre = r.nodes.at(s.anchor_a->index()).position;
  if (s.anchor_a && s.anchor_b) {
    V3 b = r.nodes.at(s.anchor_b->index()).position;
    V3 d = sub(b, centre);
    double l = norm(d);
    if (l > 0) axis = scale(d, 1 / l);
    centre = add(centre, scale(d, 0.5));
    half_length = l / 2;
  }
  (void)m;
}

// Points along a strand: its path nodes, with each wrapped segment bent round its surface.
std::vector<V3> strand_points(const ir::Model& m, const runtime::CaseResult& r, size_t e) {
  const ir::Element& el = m.elements[e];
  std::vector<V3> pts;
  for (size_t i = 0; i < el.path.size(); ++i) {
    pts.push_back(r.nodes.at(el.path[i].index()).position);
    if (i + 1 == el.path.size()) break;
    for (const runtime::WrapResult& w : r.wraps) {
      if (w.element.index() != e || w.segment != i || !w.in_contact) continue;
      const ir::Surface& s = m.surfaces.at(w.surface.index());
      V3 c, axis;
      double half = 0;
      surface_frame(m, r, s, c, axis, half);
      V3 a = sub(w.tangent_in, c), b = sub(w.tangent_out, c);
      double along_a = s.kind == ir::SurfaceKind::cylinder ? dot(a, axis) : 0;
      double along_b = s.kind == ir::SurfaceKind::cylinder ? dot(b, axis) : 0;
      V3 ra = sub(a, scale(axis, along_a)), rb = sub(b, scale(axis, along_b));
      for (int k = 0; k <= 8; ++k) {  // interpolate the direction, keep the radius
        double f = k / 8.0;
        V3 d = add(scale(ra, 1 - f), scale(rb, f));
        double n = norm(d);
        double rad = (1 - f) * norm(ra) + f * norm(rb);
        if (n > 0) d = scale(d, rad / n);
        pts.push_back(add(c, add(d, scale(axis, (1 - f) * along_a + f * along_b))));
      }
    }
  }
  return pts;
}

struct Box {
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  void take(P2 p, double pad = 0) {
    x0 = std::min(x0, p.x - pad);
    y0 = std::min(y0, p.y - pad);
    x1 = std::max(x1, p.x + pad);
    y1 = std::max(y1, p.y + pad);
  }
};

Box bounds(const ir::Model& m, const runtime::CaseResult& r, View v, const V3& along) {
  Box b;
  for (const auto& n : r.nodes) b.take(project(v, along, n.position), 3);
  for (const auto& s : m.surfaces) {
    V3 c, axis;
    double half = 0;
    surface_frame(m, r, s, c, axis, half);
    b.take(project(v, along, c), s.radius + half);
  }
  if (b.x0 > b.x1) b = Box{0, 0, 1, 1};
  return b;
}

struct Panel {
  View view;
  V3 along;          // the dorsal view's horizontal direction
  double ox, oy, s;  // picture = (p - box origin) * s + panel origin
  Box box;
  double w, h;  // px, the panel's extent (labels stay inside)
  P2 map(const V3& p) const {
    P2 q = project(view, along, p);
    return {ox + (q.x - box.x0) * s, oy + (q.y - box.y0) * s};
  }
};

void draw_bones(std::string& out, const ir::Model& m, const runtime::CaseResult& r,
                const Panel& p) {
  for (const auto& s : m.surfaces) {
    V3 c, axis;
    double half = 0;
    surface_frame(m, r, s, c, axis, half);
    if (s.kind == ir::SurfaceKind::sphere) {
      P2 q = p.map(c);
      out += fmt::format(R"~(<circle cx="{:.2f}" cy="{:.2f}" r="{:.2f}" class="bone"/>)~"
                         "\n",
                         q.x, q.y, s.radius * p.s);
    } else {
      P2 a = p.map(sub(c, scale(axis, half))), b = p.map(add(c, scale(axis, half)));
      out += fmt::format(
          R"~(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" class="shaft" stroke-width="{:.2f}"/>)~"
          "\n",
          a.x, a.y, b.x, b.y, 2 * s.radius * p.s);
    }
  }
  for (size_t e = 0; e < m.elements.size(); ++e) {
    const ir::Element& el = m.elements[e];
    if (el.kind != ir::ElementKind::bone) continue;
    P2 a = p.map(r.nodes.at(el.path.front().index()).position);
    P2 b = p.map(r.nodes.at(el.path.back().index()).position);
    out += fmt::format(
        R"~(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" class="bonebar" stroke-width="{:.2f}"/>)~"
        "\n",
        a.x, a.y, b.x, b.y, std::max(1.0, 2 * el.radius * p.s * 0.35));
  }
}

bool slack_result(const runtime::ElementResult& er) { return er.slack || er.tension <= 0; }

// A slack strand beside a taut one between the same two nodes (a force-source muscle's passive
// tendon) is drawn but not labelled, so that its "0.0" does not cover the muscle's label.
bool beside_taut(const ir::Model& m, const runtime::CaseResult& r, size_t e) {
  const ir::Element& el = m.elements[e];
  if (!slack_result(r.elements.at(e))) return false;
  for (size_t k = 0; k < m.elements.size(); ++k) {
    const ir::Element& o = m.elements[k];
    if (k == e || o.kind == ir::ElementKind::bone || slack_result(r.elements.at(k))) continue;
    if (o.path.front() == el.path.front() && o.path.back() == el.path.back()) return true;
  }
  return false;
}

// Points at fractions of a polyline's length (px), the middle first: where a label may go.
std::vector<Point> label_anchors(const std::vector<P2>& line) {
  std::vector<double> cum{0};
  for (size_t i = 1; i < line.size(); ++i)
    cum.push_back(cum.back() + std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y));
  std::vector<Point> out;
  for (double f : {0.5, 0.38, 0.62, 0.26, 0.74}) {
    double target = f * cum.back();
    size_t i = 1;
    while (i + 1 < line.size() && cum[i] < target) ++i;
    double seg = cum[i] - cum[i - 1], t = seg > 0 ? (target - cum[i - 1]) / seg : 0;
    out.push_back({line[i - 1].x + t * (line[i].x - line[i - 1].x),
                   line[i - 1].y + t * (line[i].y - line[i - 1].y)});
  }
  return out;
}

void draw_strands(std::string& out, const ir::Model& m, const runtime::CaseResult& r,
                  const Panel& p, double max_t) {
  std::vector<LabelRequest> labels;
  for (size_t e = 0; e < m.elements.size(); ++e) {
    const ir::Element& el = m.elements[e];
    if (el.kind == ir::ElementKind::bone) continue;
    const runtime::ElementResult& er = r.elements.at(e);
    auto pts = strand_points(m, r, e);
    std::string d;
    std::vector<P2> line;
    for (const V3& x : pts) {
      line.push_back(p.map(x));
      d += fmt::format("{}{:.2f},{:.2f}", d.empty() ? "M" : " L", line.back().x, line.back().y);
    }
    bool slack = slack_result(er);
    std::string colour = slack ? "#9a9a9a" : tension_colour(er.tension, max_t);
    out += fmt::format(
        R"~(<path d="{}" fill="none" stroke="{}" stroke-width="{:.2f}"{}><title>{} {:.2f} N</title></path>)~"
        "\n",
        d, colour, slack ? 1.2 : 1.5 + 2.5 * er.tension / max_t,
        slack ? R"~( stroke-dasharray="4 3")~" : "", escape(el.name), er.tension);
    size_t mid = pts.size() / 2;
    V3 at = pts.size() % 2 ? pts[mid] : scale(add(pts[mid - 1], pts[mid]), 0.5);
    if (p.view == View::lateral && at[1] < -1e-6) continue;  // the radial side is labelled
    if (beside_taut(m, r, e)) continue;
    labels.push_back({label_anchors(line), fmt::format("{} {:.1f}", escape(el.name), er.tension),
                      slack ? -1.0 : er.tension});
  }
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const V3& at = r.nodes.at(i).position;
    P2 q = p.map(at);
    out += fmt::format(
        R"~(<circle cx="{:.2f}" cy="{:.2f}" r="1.8" class="node"><title>{}</title></circle>)~"
        "\n",
        q.x, q.y, escape(m.nodes[i].name));
    // The network's nodes carry their names (the paper's letters), without the instance path;
    // grounded nodes (origins, joint centres) do not, nor the ulnar side in the lateral view.
    if (m.nodes[i].kind == ir::NodeKind::grounded) continue;
    if (p.view == View::lateral && at[1] < -1e-6) continue;
    std::string_view name = m.nodes[i].name;
    if (auto dot_at = name.rfind('.'); dot_at != std::string_view::npos)
      name = name.substr(dot_at + 1);
    out += fmt::format(R"~(<text x="{:.2f}" y="{:.2f}" class="nodename">{}</text>)~"
                       "\n",
                       q.x + 3, q.y - 3, escape(name));
  }
  out += place_labels(std::move(labels), {p.ox, p.oy, p.ox + p.w, p.oy + p.h});
}

void draw_legend(std::string& out, double x, double y, double max_t) {
  for (int k = 0; k < 10; ++k)
    out += fmt::format(R"~(<rect x="{:.1f}" y="{:.1f}" width="16" height="10" fill="{}"/>)~"
                       "\n",
                       x + 16 * k, y, tension_colour(max_t * (k + 0.5) / 10, max_t));
  out += fmt::format(R"~(<text x="{:.1f}" y="{:.1f}" class="small">0 N</text>)~"
                     "\n",
                     x, y + 22);
  out +=
      fmt::format(R"~(<text x="{:.1f}" y="{:.1f}" class="small" text-anchor="end">{:.1f} N</text>)~"
                  "\n",
                  x + 160, y + 22, max_t);
  out += fmt::format(
      R"~(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="#9a9a9a" stroke-dasharray="4 3"/>)~"
      R"~(<text x="{:.1f}" y="{:.1f}" class="small">slack</text>)~"
      "\n",
      x + 180, y + 5, x + 205, y + 5, x + 210, y + 9);
}

}  // namespace

// The XML specials of a text or attribute value escaped.
std::string escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string tension_colour(double tension, double max_tension) {
  // From pale yellow (#ffe08a) through orange to dark red (#8b0000).
  double f = max_tension > 0 ? std::clamp(tension / max_tension, 0.0, 1.0) : 0.0;
  const std::array<std::array<double, 3>, 3> stops{{{255, 224, 138}, {240, 120, 40}, {139, 0, 0}}};
  size_t i = f < 0.5 ? 0 : 1;
  double g = f < 0.5 ? f * 2 : (f - 0.5) * 2;
  auto ch = [&](size_t c) {
    return static_cast<int>(std::lround(stops[i][c] + (stops[i + 1][c] - stops[i][c]) * g));
  };
  return fmt::format("#{:02x}{:02x}{:02x}", ch(0), ch(1), ch(2));
}

std::string render_network(const ir::Model& m, const runtime::CaseResult& r,
                           std::string_view title) {
  double max_t = 0;
  for (size_t e = 0; e < m.elements.size() && e < r.elements.size(); ++e)
    if (m.elements[e].kind != ir::ElementKind::bone) max_t = std::max(max_t, r.elements[e].tension);
  if (max_t <= 0) max_t = 1;
  const double panel_w = 520, panel_h = 520, top = 50;
  std::vector<Panel> panels;
  const V3 along = dorsal_along(r);
  for (View v : {View::dorsal, View::lateral}) {
    Box b = bounds(m, r, v, along);
    double s = std::min(panel_w / (b.x1 - b.x0), (panel_h - 60) / (b.y1 - b.y0));
    panels.push_back({v, along, 20 + (v == View::dorsal ? 0 : panel_w + 20), top + 20, s, b,
                      panel_w, panel_h - 40});
  }
  std::string out = fmt::format(
      R"~(<svg xmlns="http://www.w3.org/2000/svg" width="{0}" height="{1}" viewBox="0 0 {0} {1}">)~"
      "\n",
      2 * panel_w + 60, panel_h + top + 40);
  out +=
      "<style>.bone{fill:#e4e0d8;stroke:#b8b2a6;stroke-width:0.8}"
      ".shaft{stroke:#e4e0d8;stroke-linecap:butt}.bonebar{stroke:#cfc8bb;stroke-linecap:round}"
      ".node{fill:#333}.nodename{font:bold 10px sans-serif;fill:#1a4f8a;paint-order:stroke;"
      "stroke:#fff;stroke-width:2.5px}.label{font:9px "
      "sans-serif;fill:#222;paint-order:stroke;stroke:#fff;"
      "stroke-width:2.5px;stroke-linejoin:round}.leader{stroke:#777;stroke-width:0.6}"
      ".small{font:11px sans-serif;fill:#333}.title{font:bold 15px sans-serif}"
      ".head{font:13px sans-serif;fill:#444}</style>\n";
  out += R"~(<rect width="100%" height="100%" fill="white"/>)~"
         "\n";
  out += fmt::format(R"~(<text x="20" y="24" class="title">{}</text>)~"
                     "\n",
                     escape(title));
  double tilt = std::atan2(-along[2], along[0]) * 180 / std::acos(-1.0);
  const std::string heads[] = {
      std::abs(tilt) > 0 ? fmt::format("dorsal view, tilted {:.0f} deg about y to face the "
                                       "bones (radial up)",
                                       tilt)
                         : std::string("dorsal view (radial up)"),
      "lateral view from the radial side (dorsal up)"};
  for (size_t k = 0; k < panels.size(); ++k) {
    out += fmt::format(R"~(<text x="{:.1f}" y="{:.1f}" class="head">{}</text>)~"
                       "\n",
                       panels[k].ox, top + 6, heads[k]);
    draw_bones(out, m, r, panels[k]);
    draw_strands(out, m, r, panels[k], max_t);
  }
  std::string status =
      r.report.converged()
          ? fmt::format("{}: converged in {} iterations, residual {:.2g} N",
                        runtime::to_string(r.report.solver), r.report.iterations, r.report.residual)
          : fmt::format("{}: NOT converged ({})", runtime::to_string(r.report.solver),
                        runtime::to_string(r.report.status));
  out += fmt::format(R"~(<text x="20" y="{:.1f}" class="small">{}; tensions in N</text>)~"
                     "\n",
                     panel_h + top + 25, escape(status));
  draw_legend(out, 2 * panel_w - 200, panel_h + top + 12, max_t);
  out += "</svg>\n";
  return out;
}

}  // namespace sinew::cli::svg
