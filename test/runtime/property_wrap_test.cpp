// A property over generated networks with wraps, contact and bones (seeded): every result
// newton calls converged is an equilibrium by a check written here from the returned values
// alone — at each free node the load, the contact force and each strand's reported tension
// along its reported direction (towards the next path point, or the tangent point where its
// wrap meets the surface) sum to zero — and no contact node is inside its surface. Wraps make
// the energy non-convex: where relax (1e-7 N) converges, newton's tensions equal relax's to
// 1e-6 N, or newton found another equilibrium that is stable (relax started 1e-3 mm beside
// it stays there); the solve must succeed on nearly every network. Fewer networks under the
// sanitizers (same seeds).
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <numbers>
#include <random>

#include "test/common/sanitized.hpp"
#include "test/runtime/build.hpp"

namespace sinew::test {
namespace {

constexpr int kNetworks = sinew_test::kSanitized ? 60 : 600;

ir::Vec3 scaled_unit(const ir::Vec3& from, const ir::Vec3& to, double t) {
  const ir::Vec3 d = sub(to, from);
  const double l = norm(d);
  return l > 0 ? ir::Vec3{t * d[0] / l, t * d[1] / l, t * d[2] / l} : ir::Vec3{};
}

struct Generator {
  std::mt19937 rng;
  std::uniform_real_distribution<double> unit{-1, 1}, frac{0, 1};
  Builder b;
  std::vector<ir::NodeId> anchors, free;
  ir::SurfaceId sphere, cylinder;

  explicit Generator(uint32_t seed) : rng(seed) {}

  bool outside(const ir::Vec3& p, double margin) const {
    const ir::Surface& s = b.m.surface(sphere);
    const ir::Surface& c = b.m.surface(cylinder);
    const ir::Vec3 d = sub(p, c.center);
    const double along = d[0] * c.axis[0] + d[1] * c.axis[1] + d[2] * c.axis[2];
    const ir::Vec3 radial{d[0] - along * c.axis[0], d[1] - along * c.axis[1],
                          d[2] - along * c.axis[2]};
    return dist(p, s.center) > s.radius + margin && norm(radial) > c.radius + margin;
  }

  /// A strand from `a` to `c`, wrapping `surface` on its only segment when given.
  void strand(ir::NodeId a, ir::NodeId c, std::optional<ir::SurfaceId> surface) {
    const double l = dist(b.m.node(a).position, b.m.node(c).position);
    // EA 5e3-5e4 N (strains under ~1 %: the nodes stay near their start, pressed on the
    // sphere if they start by it); rest lengths about the start length (some strands slack),
    // a wrapped one shorter, so that it stays taut around its surface.
    const double rest = l * (surface ? 0.99 + 0.01 * frac(rng) : 0.99 + 0.03 * frac(rng));
    const auto e =
        b.tendon("S" + std::to_string(b.m.elements.size()), {a, c}, 5e3 + 4.5e4 * frac(rng), rest);
    if (surface) b.m.elements[e.index()].wraps.push_back({0, *surface, 0});
  }

  ir::Model build() {
    ir::Vec3 axis{unit(rng), unit(rng), unit(rng)};
    const double n = std::max(norm(axis), 1e-3);
    axis = {axis[0] / n, axis[1] / n, axis[2] / n};
    // Both surfaces near the middle, the free nodes around them: strands to anchors on the
    // far side must wrap.
    sphere = b.surface(ir::SurfaceKind::sphere, {3 * unit(rng), 3 * unit(rng), 3 * unit(rng)},
                       8 + 6 * frac(rng));
    cylinder = b.surface(ir::SurfaceKind::cylinder, {3 * unit(rng), 3 * unit(rng), 3 * unit(rng)},
                         3 + 4 * frac(rng), axis);
    for (int i = 0; i < 6; ++i) {
      ir::Vec3 d{unit(rng), unit(rng), unit(rng)};
      const double m = std::max(norm(d), 1e-3);
      anchors.push_back(
          b.ground("G" + std::to_string(i), {100 * d[0] / m, 100 * d[1] / m, 100 * d[2] / m}));
    }
    const int count = 2 + static_cast<int>(rng() % 4);
    while (static_cast<int>(free.size()) < count) {
      ir::Vec3 p{35 * unit(rng), 35 * unit(rng), 35 * unit(rng)};
      const bool contact = rng() % 3 == 0;
      if (contact) {  // 1.5 mm off the sphere it will be pressed onto
        const ir::Surface& s = b.m.surface(sphere);
        const ir::Vec3 d = scaled_unit({}, p, s.radius + 1.5);
        p = {s.center[0] + d[0], s.center[1] + d[1], s.center[2] + d[2]};
      }
      if (!outside(p, 1) || (!contact && norm(p) < 18)) continue;
      free.push_back(b.node("N" + std::to_string(free.size()), p));
      if (contact) b.m.nodes.back().contacts.push_back(sphere);
    }
    for (size_t i = 0; i < free.size(); ++i) tie(i);
    return b.m;
  }

  /// A new anchor opposite `node` about the middle (within ~10 mm), so that a strand to it
  /// passes the surfaces there.
  ir::NodeId far_anchor(ir::NodeId node) {
    const ir::Vec3 p = b.m.node(node).position;
    const double l = norm(p);
    const ir::Vec3 q{-100 * p[0] / l + 10 * unit(rng), -100 * p[1] / l + 10 * unit(rng),
                     -100 * p[2] / l + 10 * unit(rng)};
    return b.ground("F" + std::to_string(b.m.nodes.size()), q);
  }

  void tie(size_t i) {
    const ir::NodeId node = free[i];
    const size_t first = rng() % anchors.size();
    for (size_t k = 0; k < 3 + rng() % 2; ++k) {
      const auto r = rng() % 10;  // 0-3 over the sphere, 4-5 over the cylinder
      std::optional<ir::SurfaceId> over;
      if (r < 4)
        over = sphere;
      else if (r < 6)
        over = cylinder;
      strand(node, over ? far_anchor(node) : anchors[(first + 2 * k) % 6], over);
    }
    if (i > 0) strand(node, free[rng() % i], std::nullopt);
    if (rng() % 3 == 0) b.bone("B" + std::to_string(i), node, anchors[(first + 1) % 6], 1e5);
    ir::Vec3 load{10 * unit(rng), 10 * unit(rng), 10 * unit(rng)};
    if (!b.m.node(node).contacts.empty()) {  // pressed towards the sphere it may not enter
      const ir::Vec3 in = scaled_unit(b.m.node(node).position, b.m.surface(sphere).center, 60);
      for (size_t k = 0; k < 3; ++k) load[k] = 0.3 * load[k] + in[k];
    }
    b.load(node, load);
  }
};

/// Unit direction (times t) in which a strand leaves `p`, a node on surface s where its wrap
/// starts (p is its own tangent point), toward `next`, the wrap's other tangent point, over
/// an arc of `angle` rad: along the great circle (sphere) or the helix (cylinder).
ir::Vec3 along_surface(const ir::Surface& s, const ir::Vec3& p, const ir::Vec3& next,
                       double angle, double t) {
  const Eigen::Vector3d c(s.center.data()), x(p.data()), y(next.data());
  const Eigen::Vector3d a = s.kind == ir::SurfaceKind::cylinder
                                ? Eigen::Vector3d(Eigen::Vector3d(s.axis.data()).normalized())
                                : Eigen::Vector3d::Zero();
  Eigen::Vector3d u = (x - c) - (x - c).dot(a) * a, v = (y - c) - (y - c).dot(a) * a;
  u.normalize();
  Eigen::Vector3d around = (v - v.dot(u) * u).normalized();
  if (angle > std::numbers::pi) around = -around;
  const Eigen::Vector3d d = (around * s.radius * angle + (y - x).dot(a) * a).normalized() * t;
  return {d.x(), d.y(), d.z()};
}

/// The largest force imbalance at a free node (N), from the result's values only.
double imbalance(const ir::Model& m, const runtime::CaseResult& r, double& scale) {
  std::vector<ir::Vec3> net(m.nodes.size(), ir::Vec3{});
  auto add = [&](size_t i, const ir::Vec3& f) {
    for (int k = 0; k < 3; ++k) net[i][static_cast<size_t>(k)] += f[static_cast<size_t>(k)];
  };
  for (const ir::PointLoad& load : m.cases.front().loads) add(load.node.index(), load.force);
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (r.nodes[i].contact) add(i, *r.nodes[i].contact);
  scale = 1;
  for (size_t e = 0; e < m.elements.size(); ++e) {
    const double t = r.elements[e].tension;
    scale = std::max(scale, std::abs(t));
    const auto& path = m.elements[e].path;
    for (size_t s = 0; s + 1 < path.size(); ++s) {
      const size_t a = path[s].index(), c = path[s + 1].index();
      ir::Vec3 toward_c = r.nodes[c].position, toward_a = r.nodes[a].position;
      const runtime::WrapResult* wrap = nullptr;
      for (const runtime::WrapResult& w : r.wraps)
        if (w.element.index() == e && w.segment == s && w.in_contact) wrap = &w;
      if (wrap) {
        toward_c = wrap->tangent_in;
        toward_a = wrap->tangent_out;
      }
      // An end on the surface is its own tangent point: it is pulled along the surface.
      const auto pull = [&](size_t node, const ir::Vec3& toward, const ir::Vec3& other) {
        if (wrap && dist(r.nodes[node].position, toward) < 1e-9)
          return along_surface(m.surface(wrap->surface), toward, other, wrap->wrap_angle, t);
        return scaled_unit(r.nodes[node].position, toward, t);
      };
      add(a, pull(a, toward_c, toward_a));
      add(c, pull(c, toward_a, toward_c));
    }
  }
  double worst = 0;
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].kind == ir::NodeKind::free) worst = std::max(worst, norm(net[i]));
  return worst;
}

/// N: the largest difference of two results' tensions.
double largest_difference(const runtime::CaseResult& a, const runtime::CaseResult& b) {
  double d = 0;
  for (size_t e = 0; e < a.elements.size(); ++e)
    d = std::max(d, std::abs(a.elements[e].tension - b.elements[e].tension));
  return d;
}

/// `m` starting from the free nodes of `r`, each moved by up to 1e-3 mm (seeded).
ir::Model nudged(const ir::Model& m, const runtime::CaseResult& r, uint32_t seed) {
  ir::Model out = m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-1e-3, 1e-3);
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].kind == ir::NodeKind::free)
      for (size_t k = 0; k < 3; ++k)
        out.nodes[i].position[k] = r.nodes[i].position[k] + jitter(rng);
  return out;
}

}  // namespace

TEST_CASE("random networks with wraps, contact and bones: every converged result balances",
          "[runtime][property]") {
  int converged = 0, wrapped = 0, pressed = 0, agreed = 0, relax_failed = 0;
  std::vector<uint32_t> failed, other_minimum;
  double worst_agreed = 0;
  runtime::SolverOptions tight;
  tight.threshold = 1e-7;
  for (uint32_t seed = 1; seed <= kNetworks; ++seed) {
    CAPTURE(seed);
    const ir::Model m = Generator(seed).build();
    const auto r = solve(m, runtime::SolverKind::newton);
    if (!r.report.converged()) {  // told as such; both solvers fail on these (see below)
      failed.push_back(seed);
      continue;
    }
    ++converged;
    // relax on every 4th network only: most of the others run to its 2e5-iteration cap.
    const auto relaxed = seed % 4 == 0 ? solve(m, runtime::SolverKind::relax, tight) : r;
    if (seed % 4 != 0) {
    } else if (!relaxed.report.converged()) {
      ++relax_failed;
    } else if (const double d = largest_difference(r, relaxed); d <= 1e-6) {
      ++agreed;
      worst_agreed = std::max(worst_agreed, d);
    } else {
      // Another equilibrium (contact and wraps make the energy non-convex): newton's must
      // be a stable one, not a saddle or a stray point — relax started beside it stays.
      other_minimum.push_back(seed);
      const auto beside = solve(nudged(m, r, seed), runtime::SolverKind::relax, tight);
      INFO("relax from beside newton's equilibrium moves its tensions by "
           << largest_difference(r, beside) << " N; the two equilibria differ by " << d << " N");
      REQUIRE(largest_difference(r, beside) <= 1e-5);
    }
    double scale = 1;
    REQUIRE(imbalance(m, r, scale) <= 1e-6 * scale);
    for (const runtime::WrapResult& w : r.wraps) wrapped += w.in_contact;
    const ir::Surface& sphere = m.surfaces[0];
    for (size_t i = 0; i < m.nodes.size(); ++i) {
      if (m.nodes[i].contacts.empty()) continue;
      const double d = dist(r.nodes[i].position, sphere.center);
      REQUIRE(d >= sphere.radius - 1e-6);
      pressed += r.nodes[i].contact && norm(*r.nodes[i].contact) > 0;
    }
  }
  INFO("converged " << converged << " of " << kNetworks << "; wraps in contact " << wrapped
                    << "; nodes pressed on the sphere " << pressed << "; not converged: seeds "
                    << Catch::Detail::stringify(failed) << "; relax (1e-7 N) agrees within "
                    << worst_agreed << " N on " << agreed
                    << ", found another stable equilibrium on "
                    << Catch::Detail::stringify(other_minimum) << ", did not converge on "
                    << relax_failed);
  // Measured: 596 of 600 converge. On the other four (seeds 443, 461, 508, 578) relax fails
  // too (residuals of 58-272 N at 1e-6 N): whether they have an equilibrium is not known.
  CHECK(converged >= kNetworks * 98 / 100);
  CHECK(wrapped > kNetworks);       // the family does exercise wrapping...
  CHECK(pressed > kNetworks / 20);  // ...and contact
  // Measured on all 600: relax reaches 1e-7 N on 92 within its cap; on 87 the tensions
  // agree to 8e-7 N, on 5 (seeds 76, 122, 252, 296, 577) relax ends in another equilibrium
  // and newton's is a stable one. On every 4th (as run here): 20 agree, 3 others (76, 252,
  // 296), 126 relax runs reach the cap.
  CHECK(agreed >= 4 * static_cast<int>(other_minimum.size()));
}

}  // namespace sinew::test
