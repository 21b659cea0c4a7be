// The SVG pictures: well-formed, labelled, coloured by tension.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <regex>

#include "apps/sinew/svg_labels.hpp"
#include "apps/sinew/svg_picture.hpp"

using namespace sinew;

namespace {
size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("tension colours run from pale to dark red") {
  CHECK(cli::svg::tension_colour(0, 10) == "#ffe08a");
  CHECK(cli::svg::tension_colour(10, 10) == "#8b0000");
  CHECK(cli::svg::tension_colour(50, 10) == "#8b0000");  // clamped
  CHECK(cli::svg::tension_colour(5, 10) == "#f07828");
}

TEST_CASE("a network picture draws bones, strands with their tensions, and nodes") {
  ir::Model m;
  for (auto [name, x, kind] :
       {std::tuple{"P", 0.0, ir::NodeKind::grounded}, std::tuple{"Q", 40.0, ir::NodeKind::grounded},
        std::tuple{"N", 20.0, ir::NodeKind::free}}) {
    ir::Node n;
    n.name = name;
    n.position = {x, 0, x == 20.0 ? 5.0 : 0.0};
    n.kind = kind;
    m.nodes.push_back(n);
  }
  auto element = [&](std::string name, int a, int b, ir::ElementKind k) {
    ir::Element e;
    e.name = std::move(name);
    e.kind = k;
    e.path = {ir::NodeId(a), ir::NodeId(b)};
    e.radius = k == ir::ElementKind::bone ? 4 : 0.5;
    m.elements.push_back(e);
  };
  element("BONE1", 0, 1, ir::ElementKind::bone);
  element("PN", 0, 2, ir::ElementKind::tendon);
  element("NQ", 2, 1, ir::ElementKind::tendon);
  element("PN_tendon", 0, 2, ir::ElementKind::tendon);  // slack, beside the taut PN
  runtime::CaseResult r;
  r.name = "I";
  for (const auto& n : m.nodes) {
    runtime::NodeResult nr;
    nr.position = n.position;
    r.nodes.push_back(nr);
  }
  for (auto [t, slack] : {std::pair{0.0, false}, std::pair{12.5, false}, std::pair{0.0, true},
                          std::pair{0.0, true}}) {
    runtime::ElementResult er;
    er.tension = t;
    er.slack = slack;
    r.elements.push_back(er);
  }
  std::string svg = cli::svg::render_network(m, r, "test <network>");
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(count(svg, "</svg>") == 1);
  CHECK(svg.find("test &lt;network&gt;") != std::string::npos);
  CHECK(svg.find(">PN 12.5</text>") != std::string::npos);
  CHECK(svg.find(">NQ 0.0</text>") != std::string::npos);
  CHECK(count(svg, "stroke-dasharray=\"4 3\"") >= 4);  // NQ and PN_tendon: slack, both views
  CHECK(svg.find(">PN_tendon 0.0</text>") == std::string::npos);  // beside PN: not labelled
  CHECK(svg.find("#8b0000") != std::string::npos);                // PN is the largest tension
  CHECK(svg.find("BONE1") == std::string::npos);                  // bones are not labelled
  CHECK(count(svg, "class=\"node\"") == 6);                       // 3 nodes x 2 views
  // The network's nodes carry their names (both views; N lies on the midline y = 0), the
  // grounded ones do not; the nodes lie along x, so the dorsal view is not tilted.
  CHECK(count(svg, "class=\"nodename\">N</text>") == 2);
  CHECK(svg.find("class=\"nodename\">P<") == std::string::npos);
  CHECK(svg.find(">dorsal view (radial up)<") != std::string::npos);
}

TEST_CASE("a flexed network's dorsal view faces its bones; node names lose the instance path") {
  ir::Model m;
  runtime::CaseResult r;
  // Nodes along a line 40 deg below x in the x-z plane (a flexed digit), one off the midline.
  for (int k = 0; k < 5; ++k) {
    ir::Node n;
    n.name = k == 2 ? "radial.G" : fmt::format("J{}", k);
    n.kind = k == 2 ? ir::NodeKind::free : ir::NodeKind::grounded;
    const double a = 40 * std::acos(-1.0) / 180;
    n.position = {10.0 * k * std::cos(a), k == 2 ? 3.0 : 0.0, -10.0 * k * std::sin(a)};
    m.nodes.push_back(n);
    runtime::NodeResult nr;
    nr.position = n.position;
    r.nodes.push_back(nr);
  }
  std::string svg = cli::svg::render_network(m, r, "flexed");
  CHECK(svg.find("dorsal view, tilted 40 deg about y") != std::string::npos);
  CHECK(count(svg, "class=\"nodename\">G</text>") == 2);  // radial side: also lateral
  CHECK(svg.find(">radial.G</text>") == std::string::npos);
}

TEST_CASE("the chart has a panel per case and bars for both models and the paper") {
  cli::compare::Table t;
  cli::compare::Row a;
  a.case_name = "I";
  a.element = "CD";
  a.model1 = 30;
  a.model2 = 28;
  a.paper1 = 32.2;
  a.paper2 = 29.2;
  cli::compare::Row b = a;
  b.case_name = "II";
  b.paper2.reset();
  t.rows = {a, b};
  t.cases = {{"I", {}, {}, {}, {}, 1}, {"II", {}, {}, {}, {}, 1}};
  t.model1_label = "m.sinew topology=<a>";
  t.model2_label = "m.sinew topology=b";
  std::string svg = cli::svg::render_chart(t, "chart (relax) & more");
  CHECK(svg.find(">chart (relax) &amp; more</text>") != std::string::npos);
  CHECK(svg.find(">Model 1: m.sinew topology=&lt;a&gt;</text>") != std::string::npos);
  CHECK(svg.find(">Model 2: m.sinew topology=b</text>") != std::string::npos);
  CHECK(count(svg, ">Case ") == 2);
  CHECK(count(svg, "<rect x=") == 4 + 4 + 3);  // legend 4, case I 4 bars, case II 3 bars
  CHECK(count(svg, "</svg>") == 1);
}

TEST_CASE("labels that share one anchor are spread out, inside the panel, with leaders") {
  using sinew::cli::svg::LabelRequest;
  std::vector<LabelRequest> reqs;
  for (int k = 0; k < 6; ++k)
    reqs.push_back({{{100, 100}}, fmt::format("strand{} {}.0", k, k), static_cast<double>(k)});
  std::string svg = sinew::cli::svg::place_labels(reqs, {0, 0, 200, 200});
  std::regex text_re(R"~(<text x="([-0-9.]+)" y="([-0-9.]+)" class="label">([^<]+)</text>)~");
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> boxes;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text_re);
       it != std::sregex_iterator(); ++it) {
    double x = std::stod((*it)[1]), y = std::stod((*it)[2]);
    double w = 5.2 * static_cast<double>((*it)[3].length());
    boxes.push_back({x, y - 9, x + w, y + 2});
  }
  REQUIRE(boxes.size() == 6);
  for (const Box& b : boxes) {
    CHECK(b.x0 >= 0);
    CHECK(b.x1 <= 200);
    CHECK(b.y0 >= 0);
    CHECK(b.y1 <= 200);
  }
  for (size_t i = 0; i < boxes.size(); ++i)
    for (size_t j = i + 1; j < boxes.size(); ++j) {
      bool apart = boxes[i].x1 <= boxes[j].x0 || boxes[j].x1 <= boxes[i].x0 ||
                   boxes[i].y1 <= boxes[j].y0 || boxes[j].y1 <= boxes[i].y0;
      INFO(i << " and " << j);
      CHECK(apart);
    }
  // The highest priority keeps its place at the anchor; the five others moved and have leaders.
  CHECK(svg.find(">strand5 5.0</text>") != std::string::npos);
  CHECK(svg.find(R"~(<text x="102.00" y="98.00" class="label">strand5 5.0</text>)~") !=
        std::string::npos);
  CHECK(count(svg, "class=\"leader\"") == 5);
}
