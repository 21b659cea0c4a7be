// W1004: an element whose rest length is zero, or so nearly zero against the length it starts
// at (under 1 %) that its strain starts above 99: (l - L0) / L0 is undefined or absurd, and
// the tension infinite or astronomic. The frontend rejects an exact zero (E0206), so from
// source this is the near-zero case: a length in m or um where mm was meant, or a computed
// length that came out tiny. Force-source muscles ignore their rest length. Also an element
// that is tiny against the model (rest and start length under 1e-4 of the nodes' extent): its
// end nodes nearly coincide, its direction is undefined at the start and its stiffness
// EA / L0 dwarfs the rest of the network's (a placement that moved one node onto another).
#include <fmt/format.h>

#include <cmath>

#include "lint/rules.hpp"

namespace sinew::lint {
namespace {

constexpr double kNearZeroFraction = 0.01;  ///< rest length / start length below this: reported
constexpr double kTinyFraction = 1e-4;  ///< rest and start length / model extent below: reported

/// mm: the straight length of the element's path through its nodes' start positions.
double start_length(const ir::Model& m, const ir::Element& e) {
  double total = 0;
  for (size_t k = 0; k + 1 < e.path.size(); ++k) {
    const ir::Vec3 &a = m.node(e.path[k]).position, &b = m.node(e.path[k + 1]).position;
    total += std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  }
  return total;
}

/// mm: the diagonal of the box round every node's start position.
double extent(const ir::Model& m) {
  ir::Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const auto& n : m.nodes)
    for (int k = 0; k < 3; ++k)
      lo[k] = std::min(lo[k], n.position[k]), hi[k] = std::max(hi[k], n.position[k]);
  return m.nodes.empty() ? 0.0 : std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

void report_tiny(Context& cx, const ir::Element& e, size_t i, double start, double size) {
  cx.report(
      {.code = support::Code::lint_zero_rest_length,
       .where = e.prov,
       .message = fmt::format("{} {} is {:.3g} mm long at rest and {:.3g} mm at the start, under "
                              "1e-4 of the model's {:.3g} mm extent",
                              ir::to_string(e.kind), quoted(e.name, i), e.rest_length, start,
                              size),
       .label = "its end nodes nearly coincide",
       .notes = {"its direction is undefined at the start and its stiffness EA / L0 dwarfs the "
                 "rest of the network's: the solvers may stall on it"},
       .help = "move its nodes apart (a placement may have moved one onto the other), or merge "
               "them into one node"});
}

}  // namespace

void check_zero_rest_length(Context& cx) {
  const ir::Model& m = cx.model();
  const double size = extent(m);
  for (size_t i = 0; i < m.elements.size(); ++i) {
    const ir::Element& e = m.elements[i];
    if (e.law.kind == ir::LawKind::force_source) continue;
    const double start = start_length(m, e);
    const bool zero = e.rest_length <= 1e-12;
    if (!zero && !(e.rest_length < kNearZeroFraction * start)) {
      if (e.rest_length < kTinyFraction * size && start < kTinyFraction * size)
        report_tiny(cx, e, i, start, size);
      continue;
    }
    const std::string what = std::string(ir::to_string(e.kind)) + " " + quoted(e.name, i);
    cx.report(
        {.code = support::Code::lint_zero_rest_length,
         .where = e.prov,
         .message = zero ? what + " has a rest length of zero"
                         : fmt::format("{} has a rest length of {:.3g} mm, under 1% of the {:.3g} "
                                       "mm it starts at",
                                       what, e.rest_length, start),
         .label = zero ? "rest length 0 mm"
                       : fmt::format("strain {:.3g} at the start",
                                     (start - e.rest_length) / e.rest_length),
         .notes = {"strain is (l - L0) / L0, so its tension is undefined or astronomic"},
         .help = "give the rest length in mm (the distance between its nodes is a common "
                 "choice)"});
  }
}

}  // namespace sinew::lint
