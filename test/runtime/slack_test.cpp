// Strands slack at the start (rest length beyond the start length) carry no stiffness there:
// a hanging chain of them is solved by newton's slack continuation (docs/physics.md, "When
// newton fails"). Checked against the discrete catenary computed here by shooting.
#include <catch2/catch.hpp>
#include <cmath>

#include "test/common/sanitized.hpp"
#include "test/runtime/build.hpp"

namespace sinew::test {
namespace {

using sinew_test::kSanitized;

/// A chain of `n` strands, spacing 10 mm, rest 10.5 mm, EA `ea` N, 0.01 N down on each free node.
ir::Model chain(int n, double ea) {
  Builder b;
  std::vector<ir::NodeId> nodes;
  for (int i = 0; i <= n; ++i) {
    const ir::Vec3 at{10.0 * i, 0, 0};
    nodes.push_back(i == 0 || i == n ? b.ground("A" + std::to_string(i), at)
                                     : b.node("A" + std::to_string(i), at));
  }
  for (int i = 0; i < n; ++i) b.tendon("T" + std::to_string(i), {nodes[i], nodes[i + 1]}, ea, 10.5);
  for (int i = 1; i < n; ++i) b.load(nodes[static_cast<size_t>(i)], {0, -0.01, 0});
  return b.m;
}

/// The discrete elastic catenary: horizontal tension H constant, vertical force stepping by
/// the load at each node, each strand's length from its law; H shot so the span is 10 n mm.
/// Returns the node heights (mm).
std::vector<double> catenary(int n, double ea) {
  const double w = 0.01, l0 = 10.5, span = 10.0 * n;
  auto shape = [&](double h, std::vector<double>* y) {
    double x = 0, height = 0;
    if (y) y->assign(1, 0.0);
    for (int i = 0; i < n; ++i) {
      const double v = w * ((n - 1) / 2.0 - i);  // N, upward pull of strand i on its left end
      const double t = std::hypot(h, v);
      const double l = l0 * (1 + t / ea);
      x += l * h / t;
      height -= l * v / t;
      if (y) y->push_back(height);
    }
    return x - span;
  };
  double lo = 1e-6, hi = 1e6;  // span grows with H
  for (int k = 0; k < 200; ++k) {
    const double mid = std::sqrt(lo * hi);
    (shape(mid, nullptr) < 0 ? lo : hi) = mid;
  }
  std::vector<double> y;
  shape(std::sqrt(lo * hi), &y);
  return y;
}

}  // namespace

TEST_CASE("slack chains: newton's slack continuation reaches the discrete catenary",
          "[runtime][strategy]") {
  for (const auto& [n, ea] : {std::pair{20, 785.0}, std::pair{200, 785.0}, std::pair{200, 7850.0},
                              std::pair{1000, 785.0}}) {
    if (kSanitized && n > 200) continue;  // the same code, at a tenth of the speed
    CAPTURE(n, ea);
    const ir::Model m = chain(n, ea);
    const runtime::CaseResult r = solve(m, runtime::SolverKind::newton);
    INFO(r.report.detail);
    REQUIRE(r.report.converged());
    CHECK(r.report.checked);
    const std::vector<double> y = catenary(n, ea);
    double worst = 0;
    for (int i = 0; i <= n; ++i)
      worst = std::max(
          worst, std::abs(r.nodes[static_cast<size_t>(i)].position[1] - y[static_cast<size_t>(i)]));
    CHECK(worst < 1e-6);                              // mm
    CHECK(y[static_cast<size_t>(n / 2)] < -0.1 * n);  // it does sag (by ~27 % of the span)
  }
}

// A near-inextensible chain (EA 1e5 N, E 127 GPa, 200 strands, x up to 2000 mm): positions
// that round at ~2e-13 mm move its tensions by ~2e-9 N through the laws, so no solver can
// balance it to the default 1e-9 N. It is accepted at that floor (S7005, the floor stated),
// not told unverified (it was), and it is the catenary; at a tolerance above the floor it is
// an ordinary convergence.
TEST_CASE("slack chains: a near-inextensible one converges at its rounding floor",
          "[runtime][strategy]") {
  if (kSanitized) return;
  const std::vector<double> y = catenary(200, 1e5);
  for (const double tolerance : {1e-9, 3e-8}) {
    CAPTURE(tolerance);
    runtime::SolverOptions options;
    options.tolerance = tolerance;
    const runtime::CaseResult r = solve(chain(200, 1e5), runtime::SolverKind::newton, options);
    INFO(r.report.detail);
    REQUIRE(r.report.converged());
    CHECK(r.report.checked);
    CHECK(r.report.strategy == "slack-continuation");
    if (tolerance < 1e-8) {
      CHECK(r.report.floor > tolerance);  // stated: S7005
      CHECK(r.report.floor < 1e-7);       // and far below the 2 N tensions
    } else {
      CHECK(r.report.checked_residual < tolerance);
    }
    double worst = 0;
    for (size_t i = 0; i <= 200; ++i)
      worst = std::max(worst, std::abs(r.nodes[i].position[1] - y[i]));
    CHECK(worst < 1e-6);  // mm
  }
}

}  // namespace sinew::test
