// The solved extensor models of examples/extensor: every case reaches equilibrium with both
// solvers, the two agree, and the paper's qualitative findings (EXTENSOR.md §1).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "apps/sinew/compare_run.hpp"
#include "frontend/compile.hpp"
#include "ir/verify.hpp"

using namespace sinew;
using cli::compare::ModelRun;

namespace {

const char* const kModel = SINEW_SOURCE_DIR "/examples/extensor/finger.sinew";

std::vector<cli::compare::ReferenceRow> paper() {
  std::ifstream in(SINEW_SOURCE_DIR "/examples/extensor/paper_table.csv");
  std::stringstream s;
  s << in.rdbuf();
  cli::compare::ReferenceError e;
  auto rows = cli::compare::parse_reference(s.str(), e);
  REQUIRE(rows);
  return *rows;
}

// NAME=VALUE texts as compile overrides.
void add_overrides(const std::vector<std::string>& texts, support::SourceManager& sm,
                   std::vector<frontend::Override>& out) {
  for (const auto& s : texts) {
    auto eq = s.find('=');
    support::FileId id = sm.add("<override>", s);
    out.push_back(
        {s.substr(0, eq), s.substr(eq + 1), support::Span{id, 0, static_cast<uint32_t>(s.size())}});
  }
}

// Compiles the model with `variants` and `sets` (NAME=VALUE), fails the test on any error.
ir::Model compile(const std::vector<std::string>& variants,
                  const std::vector<std::string>& sets = {}) {
  support::SourceManager sm;
  support::DiagnosticEngine diags(sm);
  frontend::CompileOptions options;
  add_overrides(variants, sm, options.variants);
  add_overrides(sets, sm, options.sets);
  auto model = frontend::compile_file(kModel, sm, diags, options);
  INFO("diagnostics: " << diags.diagnostics().size());
  REQUIRE(model);
  REQUIRE(ir::verify(*model, diags));
  return std::move(*model);
}

ModelRun solve(const std::vector<std::string>& variants, runtime::SolverKind solver,
               double relax_threshold_N = 0.25) {
  runtime::SolverOptions o;
  o.solver = solver;
  o.threshold = relax_threshold_N;
  return cli::compare::solve_reference_cases(compile(variants), paper(), o, "radial");
}

const std::vector<std::string> kModel1 = {"topology=winslow"};
const std::vector<std::string> kModel2 = {"topology=garcia_elias", "layout=m2a"};
const std::vector<std::string> kModel2b = {"topology=garcia_elias", "layout=m2b"};

}  // namespace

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

TEST_CASE("the paper's findings on the default geometry (relax, M2-a)") {
  auto ref = paper();
  ModelRun m1 = solve(kModel1, runtime::SolverKind::relax);
  ModelRun m2 = solve(kModel2, runtime::SolverKind::relax);
  cli::compare::Table t = cli::compare::compare_runs(ref, m1, m2);
  cli::compare::Findings f = cli::compare::findings(t);
  INFO(cli::compare::render_table(t));
  SECTION("Model 1, Case II: the central band AC is slack") {
    CHECK(*m1.tension("II", "AC") < 0.05);
  }
  SECTION("Model 1, Case II: AF carries load, but a fifth of the paper's 3.4 N") {
    // The finding holds (AC < 0.05 N, AF > 0.5 N) only because the unloaded EC's tendon holds
    // A; AF stays small since G sends most of DI through GC (docs/extensor.md).
    CHECK(f.m1_case2_ac_slack == true);
    CHECK(*m1.tension("II", "AF") < 1.5);
    CHECK(*m1.tension("II", "GC") > *m1.tension("II", "GF") + *m1.tension("II", "FE"));
  }
  SECTION("Case I: BC of Model 2 carries several times AC of Model 1") {
    CHECK(f.case1_bc_over_ac == true);
    CHECK(*f.bc_ac_ratio > 2.0);
  }
  SECTION("the topology effect is largest in Case I and smallest in Case III") {
    CHECK(f.effect_order == true);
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

TEST_CASE("a passive tendon is slack whenever its muscle pulls, and holds its node otherwise") {
  for (const auto& sets : {kModel1, kModel2, kModel2b}) {
    ModelRun relax = solve(sets, runtime::SolverKind::relax);
    for (const auto& [muscle, tendon] : {std::pair{"EC", "EC_tendon"}, std::pair{"DI", "DI_tendon"},
                                         std::pair{"PI", "PI_tendon"}}) {
      for (const char* c : {"I", "II", "III"}) {
        INFO(sets.back() << " case " << c << ": " << tendon);
        auto t = relax.tension(c, tendon);
        auto m = relax.tension(c, muscle);
        REQUIRE(t);
        REQUIRE(m);
        if (*m > 0) CHECK(*t < 0.01);
      }
    }
    // Model 1, Case II: the unloaded EC's tendon holds A, which AF pulls distally.
    if (sets == kModel1) CHECK(*relax.tension("II", "EC_tendon") > 0.5);
  }
}
