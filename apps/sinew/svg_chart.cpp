// The comparison chart: one panel per case, grouped bars per element.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "apps/sinew/svg_picture.hpp"

namespace sinew::cli::svg {
namespace {

struct Series {
  const char* label;
  const char* colour;
  bool hatched;
  std::optional<double> compare::Row::*value;
};
const Series kSeries[] = {
    {"Model 1 (sinew)", "#1f5fa8", false, &compare::Row::model1},
    {"Model 1 (paper)", "#1f5fa8", true, &compare::Row::paper1},
    {"Model 2 (sinew)", "#c0392b", false, &compare::Row::model2},
    {"Model 2 (paper)", "#c0392b", true, &compare::Row::paper2},
};

double nice_ceiling(double x) {
  if (x <= 0) return 1;
  double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= x) return m * p;
  return 10 * p;
}

void bar(std::string& out, double x, double y0, double w, double h, const Series& s) {
  if (s.hatched)
    out += fmt::format(
        R"~(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="url(#hatch{})" stroke="{}" stroke-width="1"/>)~"
        "\n",
        x, y0 - h, w, h, s.colour[1] == '1' ? 1 : 2, s.colour);
  else
    out += fmt::format(R"~(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="{}"/>)~"
                       "\n",
                       x, y0 - h, w, h, s.colour);
}

}  // namespace

std::string render_chart(const compare::Table& t, std::string_view title) {
  std::vector<std::string> cases;
  for (const auto& c : t.cases) cases.push_back(c.case_name);
  double max_v = 0;
  size_t max_rows = 1;
  for (const auto& c : cases) {
    size_t n = 0;
    for (const auto& r : t.rows) {
      if (r.case_name != c) continue;
      ++n;
      for (const Series& s : kSeries)
        if (r.*(s.value)) max_v = std::max(max_v, *(r.*(s.value)));
    }
    max_rows = std::max(max_rows, n);
  }
  const double top_v = nice_ceiling(max_v);
  const double group_w = 64, left = 60, panel_h = 220, gap = 70, top = 115;
  // Wide enough for the bars and for the title (bold 15 px: about 8.6 px per character).
  const double width = std::max({660.0, left + static_cast<double>(max_rows) * group_w + 40,
                                 left + 8.6 * static_cast<double>(title.size()) + 20});
  const double height = top + static_cast<double>(cases.size()) * (panel_h + gap) + 10;
  std::string out = fmt::format(
      R"~(<svg xmlns="http://www.w3.org/2000/svg" width="{0:.0f}" height="{1:.0f}" viewBox="0 0 {0:.0f} {1:.0f}">)~"
      "\n",
      width, height);
  out += "<defs>";
  for (int k = 1; k <= 2; ++k)
    out += fmt::format(
        R"~(<pattern id="hatch{}" width="5" height="5" patternUnits="userSpaceOnUse" patternTransform="rotate(45)">)~"
        R"~(<rect width="5" height="5" fill="white"/><line x1="0" y1="0" x2="0" y2="5" stroke="{}" stroke-width="2.5"/></pattern>)~",
        k, k == 1 ? "#1f5fa8" : "#c0392b");
  out +=
      "</defs>\n<style>.t{font:bold 15px sans-serif}.a{font:11px sans-serif;fill:#333}"
      ".h{font:bold 13px sans-serif}</style>\n";
  out += R"~(<rect width="100%" height="100%" fill="white"/>)~"
         "\n";
  out += fmt::format(R"~(<text x="{}" y="22" class="t">{}</text>)~"
                     "\n",
                     left, escape(title));
  out += fmt::format(
      R"~(<text x="{0}" y="38" class="a">Model 1: {1}</text><text x="{0}" y="52" class="a">Model 2: {2}</text>)~"
      "\n",
      left, escape(t.model1_label), escape(t.model2_label));
  for (size_t k = 0; k < 4; ++k) {  // legend
    double x = left + 145 * static_cast<double>(k);
    bar(out, x, 78, 14, 12, kSeries[k]);
    out += fmt::format(R"~(<text x="{:.1f}" y="76" class="a">{}</text>)~"
                       "\n",
                       x + 18, kSeries[k].label);
  }
  for (size_t c = 0; c < cases.size(); ++c) {
    double y0 = top + static_cast<double>(c) * (panel_h + gap) + panel_h;
    out += fmt::format(R"~(<text x="{}" y="{:.1f}" class="h">Case {}</text>)~"
                       "\n",
                       left, y0 - panel_h - 8, cases[c]);
    for (int g = 0; g <= 4; ++g) {  // grid and axis labels, N
      double v = top_v * g / 4, y = y0 - panel_h * g / 4;
      out += fmt::format(
          R"~(<line x1="{}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="#ddd"/><text x="{}" y="{:.1f}" class="a" text-anchor="end">{:g}</text>)~"
          "\n",
          left, y, width - 30, y, left - 6, y + 4, v);
    }
    out += fmt::format(
        R"~(<text x="14" y="{:.1f}" class="a" transform="rotate(-90 14 {:.1f})">tension [N]</text>)~"
        "\n",
        y0 - panel_h / 2, y0 - panel_h / 2);
    size_t i = 0;
    for (const auto& r : t.rows) {
      if (r.case_name != cases[c]) continue;
      double gx = left + static_cast<double>(i++) * group_w + 6;
      for (size_t k = 0; k < 4; ++k) {
        const auto& v = r.*(kSeries[k].value);
        if (v)
          bar(out, gx + 13 * static_cast<double>(k), y0, 12, std::max(0.0, *v) / top_v * panel_h,
              kSeries[k]);
      }
      out += fmt::format(R"~(<text x="{:.1f}" y="{:.1f}" class="a" text-anchor="middle">{}</text>)~"
                         "\n",
                         gx + 26, y0 + 15, r.element);
    }
  }
  out += "</svg>\n";
  return out;
}

}  // namespace sinew::cli::svg
