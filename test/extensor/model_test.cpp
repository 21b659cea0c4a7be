// The solved extensor models of studies/extensor: every case reaches equilibrium with both
// solvers, the two agree, and the paper's qualitative findings (EXTENSOR.md §1).
#include <catch2/catch.hpp>
#include <cmath>

#include "test/extensor/study.hpp"

using namespace sinew;
using cli::compare::ModelRun;

using namespace sinew::extensor_test;

TEST_CASE("every case reaches equilibrium with relax and newton, and the two agree") {
  for (const auto& sets : {kModel1, kModel2, kModel2b}) {
    ModelRun newton = solve(sets, runtime::SolverKind::newton);
    ModelRun relax = solve(sets, runtime::SolverKind::relax);
    // relax's 0.25 N residual allows tension errors of over 1 N here (EH in Case III: 8.5 N
    // against 7.0 N), so the equilibria are compared at a 0.01 N residual.
    ModelRun tight = solve(sets, runtime::SolverKind::relax, 0.01);
    REQUIRE(newton.results.size() == 3);
    REQUIRE(relax.results.size() == 3);
    REQUIRE(tight.results.size() == 3);
    CHECK(newton.missing.empty());
    for (size_t c = 0; c < 3; ++c) {
      INFO(sets.back() << " case " << newton.results[c].name);
      CHECK(relax.results[c].report.converged());
      CHECK(relax.results[c].report.residual < 0.25);
      CHECK(tight.results[c].report.converged());
      CHECK(newton.results[c].report.converged());
      CHECK(newton.results[c].report.residual < 1e-6);
      for (size_t e = 0; e < newton.model.elements.size(); ++e) {
        INFO("element " << newton.model.elements[e].name);
        // Same equilibrium: within 2 N at relax's 0.25 N threshold, 0.2 N at 0.01 N.
        CHECK(std::abs(newton.results[c].elements[e].tension -
                       relax.results[c].elements[e].tension) < 2.0);
        CHECK(std::abs(newton.results[c].elements[e].tension -
                       tight.results[c].elements[e].tension) < 0.2);
      }
    }
  }
}

TEST_CASE("the network starts unstressed: rest lengths are the wrapped start lengths") {
  // With every input at 0 N the start is the equilibrium: a wrapped strand whose rest length
  // missed its helix or its arc round a joint would start stretched (EA = 785 N: 0.1 mm on
  // 30 mm is 2.6 N). Also with the robustness shifts applied.
  for (const auto& sets : {kModel1, kModel2, kModel2b}) {
    for (const auto& shifts :
         {std::vector<std::string>{},
          std::vector<std::string>{"shift_F=2mm", "shift_G=-2mm", "shift_B=2mm", "shift_I=-2mm"}}) {
      ir::Model m = compile(sets, shifts);
      ir::LoadCase rest;
      rest.name = "rest";
      for (const char* muscle : {"EC", "DI", "PI"}) {
        auto id = m.find_element(muscle);
        REQUIRE(id);
        rest.muscles.push_back(ir::MuscleSetting{});
        rest.muscles.back().element = *id;
        rest.muscles.back().force = 0.0;
      }
      rest.prov = ir::ProvId(static_cast<int32_t>(m.provenance.size()));
      m.provenance.emplace_back();
      m.cases.push_back(rest);
      runtime::SolverOptions o;
      o.solver = runtime::SolverKind::relax;
      runtime::CaseResult r =
          runtime::solve_case(m, ir::CaseId(static_cast<int32_t>(m.cases.size() - 1)), o);
      REQUIRE(r.report.converged());
      for (size_t e = 0; e < m.elements.size(); ++e) {
        INFO(sets.back() << " shifts " << shifts.size() << ", element " << m.elements[e].name);
        if (m.elements[e].kind == ir::ElementKind::bone) continue;
        CHECK(std::abs(r.elements[e].tension) < 0.01);
      }
    }
  }
}

TEST_CASE("the ulnar side is the MIRROR image of the radial side, and so is the equilibrium") {
  for (const auto& sets : {kModel1, kModel2, kModel2b}) {
    ModelRun relax = solve(sets, runtime::SolverKind::relax);
    REQUIRE(relax.model.mirrors.size() == 1);
    CHECK(relax.model.mirrors[0].name == "ulnar");
    CHECK(relax.model.mirrors[0].elements.size() >= 4);  // AF, GF, FE, GC (+ IG, BI or AG)
    auto pairs = cli::compare::asymmetries(relax);
    CHECK(pairs.size() == 3);  // every case converged and has mirrored elements
    for (const auto& a : pairs) {
      INFO(sets.back() << " case " << a.case_name << ": " << a.element << " / " << a.image);
      // Same equilibrium on both sides within twice relax's 0.25 N residual threshold.
      CHECK(a.difference < 0.5);
    }
  }
}

TEST_CASE("an input of 0 N carries 0 N: nothing pulls through an undriven muscle's origin") {
  // A passive tendon beside a force source (as the model had once) would hold its node and
  // load the origin in the cases that do not drive it (EC_tendon 1.6 N in Model 1, Case II).
  for (const auto& sets : {kModel1, kModel2, kModel2b}) {
    ModelRun newton = solve(sets, runtime::SolverKind::newton);
    const std::vector<std::pair<const char*, std::vector<const char*>>> undriven = {
        {"II", {"EC0"}}, {"III", {"radial.IO", "ulnar.IO"}}};
    for (const auto& [c, origins] : undriven) {
      const runtime::CaseResult& r = newton.results[newton.by_case.at(c)];
      REQUIRE(r.report.converged());
      for (const char* origin : origins) {
        INFO(sets.back() << " case " << c << ": " << origin);
        auto id = newton.model.find_node(origin);
        REQUIRE(id);
        const auto& reaction = r.nodes[id->index()].reaction;
        REQUIRE(reaction);
        CHECK(std::hypot((*reaction)[0], (*reaction)[1], (*reaction)[2]) < 1e-9);
      }
    }
  }
}

TEST_CASE("no strand passes through bone, in any case of any network (S7010/S7011 silent)") {
  for (const auto& sets : {kModel1, kModel2, kModel2b}) {
    for (bool calibrated : {false, true}) {
      ModelRun newton = solve(sets, runtime::SolverKind::newton, 0.25,
                              calibrated ? calibrated_sets() : std::vector<std::string>{});
      for (const auto& r : newton.results) {
        REQUIRE(r.report.converged());
        for (const auto& f : r.surface_findings) {
          INFO(sets.back() << (calibrated ? " calibrated" : "") << " case " << r.name << ": "
                           << newton.model.elements[f.element.index()].name << " "
                           << newton.model.surfaces[f.surface.index()].name << " by " << f.depth
                           << " mm");
          CHECK(false);
        }
      }
    }
  }
}
