// Label placement for the network picture: each strand's "NAME tension" label goes where it
// covers no other label, near its strand, with a thin leader line when it had to move away.
#pragma once
#include <string>
#include <vector>

namespace sinew::cli::svg {

struct Point {
  double x = 0, y = 0;  ///< picture px, y down
};

struct LabelRequest {
  std::vector<Point> anchors;  ///< points on the strand, best first (px)
  std::string text;            ///< escaped SVG text
  double priority = 0;         ///< larger is placed first (e.g. the tension)
};

struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< px
};

/// SVG for the labels: `<text>` elements (class `label`), and `<line>` leaders (class `leader`)
/// for labels placed away from their anchor. Labels stay inside `area`; a label that finds no
/// free place near its strand goes where it overlaps least.
std::string place_labels(std::vector<LabelRequest> requests, const Rect& area);

}  // namespace sinew::cli::svg
