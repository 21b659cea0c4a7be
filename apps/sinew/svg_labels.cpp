#include "apps/sinew/svg_labels.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sinew::cli::svg {
namespace {

// The label font is 9 px sans-serif: about 5.2 px per character, 9 px tall.
constexpr double kCharWidth = 5.2, kHeight = 9, kGap = 1.5;

Rect box_at(const Point& baseline_left, size_t chars) {
  return {baseline_left.x - kGap, baseline_left.y - kHeight - kGap,
          baseline_left.x + kCharWidth * static_cast<double>(chars) + kGap,
          baseline_left.y + 2 + kGap};
}

double overlap(const Rect& a, const Rect& b) {
  double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  double h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  return w > 0 && h > 0 ? w * h : 0;
}

bool inside(const Rect& r, const Rect& area) {
  return r.x0 >= area.x0 && r.y0 >= area.y0 && r.x1 <= area.x1 && r.y1 <= area.y1;
}

struct Candidate {
  Point text;    ///< baseline left of the text
  Point anchor;  ///< the strand point it labels
  double distance = 0;
};

// Text positions round each anchor, nearest first: just above-right of the point, then on
// rings of growing radius (the label's nearest corner on the ring).
std::vector<Candidate> candidates(const LabelRequest& req, double width) {
  std::vector<Candidate> out;
  for (const Point& a : req.anchors) out.push_back({{a.x + 2, a.y - 2}, a, 0});
  constexpr int kAngles = 12;
  for (double radius : {10.0, 18.0, 28.0, 40.0, 56.0, 76.0})
    for (const Point& a : req.anchors)
      for (int k = 0; k < kAngles; ++k) {
        double phi = 2 * std::numbers::pi * k / kAngles;
        double dx = radius * std::cos(phi), dy = radius * std::sin(phi);
        Point t{a.x + dx + (dx < 0 ? -width : 0), a.y + dy + (dy > 0 ? kHeight : 0)};
        out.push_back({t, a, radius});
      }
  return out;
}

}  // namespace

std::string place_labels(std::vector<LabelRequest> requests, const Rect& area) {
  std::stable_sort(
      requests.begin(), requests.end(),
      [](const LabelRequest& a, const LabelRequest& b) { return a.priority > b.priority; });
  std::vector<Rect> placed;
  std::string text, leaders;
  for (const LabelRequest& req : requests) {
    if (req.anchors.empty()) continue;
    size_t chars = req.text.size();
    double width = kCharWidth * static_cast<double>(chars);
    const Candidate* best = nullptr;
    double best_cost = INFINITY;
    auto all = candidates(req, width);
    for (const Candidate& c : all) {
      Rect r = box_at(c.text, chars);
      if (!inside(r, area)) continue;
      double cost = 0;
      for (const Rect& p : placed) cost += overlap(r, p);
      if (cost == 0) {
        best = &c;
        break;
      }
      cost += 1e6;  // any overlap is worse than any distance
      if (cost < best_cost) best_cost = cost, best = &c;
    }
    if (!best) best = &all.front();
    placed.push_back(box_at(best->text, chars));
    text += fmt::format(R"~(<text x="{:.2f}" y="{:.2f}" class="label">{}</text>)~"
                        "\n",
                        best->text.x, best->text.y, req.text);
    if (best->distance > 0) {
      Rect r = placed.back();  // leader from the anchor to the label box's nearest point
      double lx = std::clamp(best->anchor.x, r.x0, r.x1),
             ly = std::clamp(best->anchor.y, r.y0, r.y1);
      leaders +=
          fmt::format(R"~(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" class="leader"/>)~"
                      "\n",
                      best->anchor.x, best->anchor.y, lx, ly);
    }
  }
  return leaders + text;
}

}  // namespace sinew::cli::svg
