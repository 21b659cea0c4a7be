// The posture sweep as biomechanics papers draw it: moment arm and excursion against the
// joint's flexion, one line per strand, in two panels sharing the angle axis.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "apps/sinew/svg_picture.hpp"

namespace sinew::cli::svg {
namespace {

constexpr double kLeft = 70, kPlotW = 520, kPlotH = 230, kTop = 60, kGap = 70;
const char* const kColours[] = {"#1f5fa8", "#c0392b", "#27ae60", "#8e44ad", "#e67e22",
                                "#16a085", "#7f8c8d", "#d35400", "#2c3e50", "#b7950b"};
// After the ten colours, the same ten dashed, dotted, dash-dotted: 40 strands stay apart.
const char* const kDashes[] = {"", "7 3", "2 2.5", "8 3 2 3"};

/// Strand i's line: its colour and, from the eleventh on, a dash pattern.
struct LineStyle {
  const char* colour;
  std::string dash;  ///< ` stroke-dasharray="..."` or empty
};

LineStyle line_style(size_t i) {
  const size_t n = std::size(kColours);
  const char* dash = kDashes[(i / n) % std::size(kDashes)];
  return {kColours[i % n], *dash ? fmt::format(R"~( stroke-dasharray="{}")~", dash) : ""};
}

struct Axis {
  double lo = 0, hi = 1, step = 1;
  double at(double v, double from, double length) const {
    return from + (v - lo) / (hi - lo) * length;
  }
};

// Ticks at multiples of a 1-2-2.5-5 step, about five of them, covering [lo, hi].
Axis nice_axis(double lo, double hi) {
  if (!(hi > lo)) {
    lo -= 1;
    hi += 1;
  }
  const double raw = (hi - lo) / 5, p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * p;
  for (double m : {1.0, 2.0, 2.5, 5.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step, step};
}

struct Strand {
  ir::ElementId element;
  std::vector<const runtime::ExcursionRow*> rows;
};

std::vector<Strand> strands_of(const std::vector<runtime::ExcursionRow>& rows) {
  std::vector<Strand> out;
  for (const auto& r : rows) {
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const Strand& s) { return s.element == r.element; });
    if (it == out.end()) it = out.insert(out.end(), Strand{r.element, {}});
    it->rows.push_back(&r);
  }
  return out;
}

struct Panel {
  const char* quantity;  ///< data attribute and axis label
  const char* label;
  double (*value)(const runtime::ExcursionRow&);
  bool crossing_only;  ///< plot only the rows of strands that cross the joint
};

double moment_arm_of(const runtime::ExcursionRow& r) { return r.moment_arm; }
double excursion_of(const runtime::ExcursionRow& r) { return r.excursion; }
double tension_of(const runtime::ExcursionRow& r) { return r.tension.value_or(0); }

void axes(std::string& out, const Axis& x, const Axis& y, double y0, const Panel& p,
          std::string_view joint) {
  out += fmt::format(R"~(<g class="panel" data-quantity="{}" data-x-min="{}" data-x-max="{}" )~"
                     R"~(data-y-min="{}" data-y-max="{}" data-left="{}" data-top="{}" )~"
                     R"~(data-width="{}" data-height="{}">)~"
                     "\n",
                     p.quantity, x.lo, x.hi, y.lo, y.hi, kLeft, y0, kPlotW, kPlotH);
  for (double v = y.lo; v <= y.hi + y.step / 2; v += y.step) {
    const double py = y.at(v, y0 + kPlotH, -kPlotH);
    out += fmt::format(
        R"~(<line x1="{}" y1="{:.3f}" x2="{}" y2="{:.3f}" stroke="#ddd"/><text x="{}" y="{:.3f}" class="a" text-anchor="end">{:g}</text>)~"
        "\n",
        kLeft, py, kLeft + kPlotW, py, kLeft - 6, py + 4, std::abs(v) < y.step / 1e6 ? 0.0 : v);
  }
  for (double v = x.lo; v <= x.hi + x.step / 2; v += x.step) {
    const double px = x.at(v, kLeft, kPlotW);
    out += fmt::format(
        R"~(<line x1="{0:.3f}" y1="{1}" x2="{0:.3f}" y2="{2}" stroke="#eee"/><text x="{0:.3f}" y="{3}" class="a" text-anchor="middle">{4:g}</text>)~"
        "\n",
        px, y0, y0 + kPlotH, y0 + kPlotH + 15, v);
  }
  out += fmt::format(
      R"~(<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#333"/>)~"
      "\n"
      R"~(<text x="{}" y="{}" class="a" text-anchor="middle">flexion of {} (deg)</text>)~"
      "\n"
      R"~(<text x="18" y="{:.1f}" class="a" text-anchor="middle" transform="rotate(-90 18 {:.1f})">{}</text>)~"
      "\n",
      kLeft, y0, kPlotW, kPlotH, kLeft + kPlotW / 2, y0 + kPlotH + 32, escape(joint),
      y0 + kPlotH / 2, y0 + kPlotH / 2, p.label);
}

void series(std::string& out, const ir::Model& m, const Strand& s, const LineStyle& style,
            const Axis& x, const Axis& y, double y0, const Panel& p) {
  const char* colour = style.colour;
  std::vector<const runtime::ExcursionRow*> rows;
  for (const auto* r : s.rows)
    if (r->crosses || !p.crossing_only) rows.push_back(r);
  if (rows.empty()) return;
  std::string points;
  for (const auto* r : rows)
    points += fmt::format("{}{:.3f},{:.3f}", points.empty() ? "" : " ",
                          x.at(sweep_degrees(r->flexion), kLeft, kPlotW),
                          y.at(p.value(*r), y0 + kPlotH, -kPlotH));
  out += fmt::format(R"~(<g class="series" data-element="{}">)~"
                     "\n"
                     R"~(<polyline points="{}" fill="none" stroke="{}" stroke-width="1.8"{}/>)~"
                     "\n",
                     escape(m.element(s.element).name), points, colour, style.dash);
  // The numbers themselves beside the drawn points, so a reader (or a test) gets them back.
  for (const auto* r : rows)
    out += fmt::format(
        R"~(<circle cx="{:.3f}" cy="{:.3f}" r="2.2" fill="{}" data-flexion-deg="{}" data-value="{}"/>)~"
        "\n",
        x.at(sweep_degrees(r->flexion), kLeft, kPlotW), y.at(p.value(*r), y0 + kPlotH, -kPlotH),
        colour, sweep_degrees(r->flexion), p.value(*r));
  out += "</g>\n";
}

}  // namespace

std::string render_sweep(const ir::Model& model, std::string_view joint,
                         const std::vector<runtime::ExcursionRow>& rows, std::string_view title) {
  std::vector<Panel> panels = {{"moment_arm_mm", "moment arm (mm)", &moment_arm_of, true},
                               {"excursion_mm", "excursion (mm)", &excursion_of, false}};
  const bool solved =
      std::any_of(rows.begin(), rows.end(), [](const auto& r) { return r.tension; });
  if (solved) panels.push_back({"tension_N", "tension (N)", &tension_of, false});
  const auto strands = strands_of(rows);
  double fmin = 0, fmax = 0;
  if (!rows.empty()) {
    fmin = fmax = sweep_degrees(rows.front().flexion);
    for (const auto& r : rows) {
      fmin = std::min(fmin, sweep_degrees(r.flexion));
      fmax = std::max(fmax, sweep_degrees(r.flexion));
    }
  }
  const Axis x = nice_axis(fmin, fmax);
  const double legend_w = 150;
  // Wide enough for the title (bold 15 px: ~9 px a character), tall enough for the legend.
  const double width = std::max(kLeft + kPlotW + legend_w + 20,
                                kLeft + 9.0 * static_cast<double>(title.size()) + 20);
  const double height = std::max(kTop + static_cast<double>(panels.size()) * (kPlotH + kGap),
                                 kTop + 10 + 18 * static_cast<double>(strands.size()) + 20);
  std::string out = fmt::format(
      R"~(<svg xmlns="http://www.w3.org/2000/svg" width="{0:.0f}" height="{1:.0f}" viewBox="0 0 {0:.0f} {1:.0f}">)~"
      "\n<style>.t{{font:bold 15px sans-serif}}.a{{font:11px sans-serif;fill:#333}}</style>\n"
      R"~(<rect width="100%" height="100%" fill="white"/>)~"
      "\n"
      R"~(<text x="{2}" y="24" class="t">{3}</text>)~"
      "\n",
      width, height, kLeft, escape(title));
  for (size_t k = 0; k < panels.size(); ++k) {
    const Panel& p = panels[k];
    double lo = 0, hi = 0;  // 0 is always on the axis: the sign of a moment arm matters
    for (const auto& r : rows) {
      lo = std::min(lo, p.value(r));
      hi = std::max(hi, p.value(r));
    }
    const Axis y = nice_axis(lo, hi);
    const double y0 = kTop + static_cast<double>(k) * (kPlotH + kGap);
    axes(out, x, y, y0, p, joint);
    for (size_t i = 0; i < strands.size(); ++i)
      series(out, model, strands[i], line_style(i), x, y, y0, p);
    out += "</g>\n";
  }
  for (size_t i = 0; i < strands.size(); ++i) {  // the legend: one entry per strand
    const double ly = kTop + 10 + 18 * static_cast<double>(i);
    const double lx = kLeft + kPlotW + 20;
    out += fmt::format(
        R"~(<g class="legend"><line x1="{0}" y1="{1}" x2="{2}" y2="{1}" stroke="{3}" stroke-width="2.5"{7}/><text x="{4}" y="{5}" class="a">{6}</text></g>)~"
        "\n",
        lx, ly, lx + 22, line_style(i).colour, lx + 28, ly + 4,
        escape(model.element(strands[i].element).name), line_style(i).dash);
  }
  out += "</svg>\n";
  return out;
}

}  // namespace sinew::cli::svg
