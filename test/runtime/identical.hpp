// Two solve results compared field by field, doubles with == (bit for bit, up to the sign
// of zero): for tests that a different way of computing the same solve (a kept set-up)
// changes nothing at all. Used by test/runtime and test/batch.
#pragma once
#include <catch2/catch.hpp>

#include "runtime/solve.hpp"

namespace sinew::test {

inline void require_identical(const runtime::SolveReport& a, const runtime::SolveReport& b) {
  CHECK(a.status == b.status);
  CHECK(a.solver == b.solver);
  CHECK(a.iterations == b.iterations);
  CHECK(a.residual == b.residual);
  CHECK(a.worst_node == b.worst_node);
  CHECK(a.free_direction == b.free_direction);
  CHECK(a.detail == b.detail);
  CHECK(a.floor == b.floor);
  CHECK(a.unloaded == b.unloaded);
  CHECK(a.strategy == b.strategy);
  CHECK(a.checked_residual == b.checked_residual);
  CHECK(a.checked == b.checked);
  REQUIRE(a.attempts.size() == b.attempts.size());
  for (size_t i = 0; i < a.attempts.size(); ++i) {
    CHECK(a.attempts[i].strategy == b.attempts[i].strategy);
    CHECK(a.attempts[i].status == b.attempts[i].status);
    CHECK(a.attempts[i].iterations == b.attempts[i].iterations);
    CHECK(a.attempts[i].relax_iterations == b.attempts[i].relax_iterations);
    CHECK(a.attempts[i].residual == b.attempts[i].residual);
    CHECK(a.attempts[i].detail == b.attempts[i].detail);
  }
}

inline void require_identical(const runtime::CaseResult& a, const runtime::CaseResult& b) {
  CHECK(a.name == b.name);
  require_identical(a.report, b.report);
  REQUIRE(a.elements.size() == b.elements.size());
  for (size_t e = 0; e < a.elements.size(); ++e) {
    INFO("element " << e);
    CHECK(a.elements[e].tension == b.elements[e].tension);
    CHECK(a.elements[e].length == b.elements[e].length);
    CHECK(a.elements[e].rest_length == b.elements[e].rest_length);
    CHECK(a.elements[e].slack == b.elements[e].slack);
    CHECK(a.elements[e].radius == b.elements[e].radius);
  }
  REQUIRE(a.nodes.size() == b.nodes.size());
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    INFO("node " << i);
    CHECK(a.nodes[i].position == b.nodes[i].position);
    CHECK(a.nodes[i].reaction == b.nodes[i].reaction);
    CHECK(a.nodes[i].contact == b.nodes[i].contact);
  }
  REQUIRE(a.surfaces.size() == b.surfaces.size());
  for (size_t s = 0; s < a.surfaces.size(); ++s)
    CHECK(a.surfaces[s].reaction == b.surfaces[s].reaction);
  REQUIRE(a.wraps.size() == b.wraps.size());
  for (size_t w = 0; w < a.wraps.size(); ++w) {
    CHECK(a.wraps[w].in_contact == b.wraps[w].in_contact);
    CHECK(a.wraps[w].wrap_angle == b.wraps[w].wrap_angle);
    CHECK(a.wraps[w].tangent_in == b.wraps[w].tangent_in);
    CHECK(a.wraps[w].tangent_out == b.wraps[w].tangent_out);
  }
  REQUIRE(a.surface_findings.size() == b.surface_findings.size());
  for (size_t f = 0; f < a.surface_findings.size(); ++f) {
    CHECK(a.surface_findings[f].kind == b.surface_findings[f].kind);
    CHECK(a.surface_findings[f].node == b.surface_findings[f].node);
    CHECK(a.surface_findings[f].depth == b.surface_findings[f].depth);
  }
}

}  // namespace sinew::test
