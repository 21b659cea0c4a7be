// The solved extensor models of examples/extensor: every case reaches equilibrium with both
// solvers, the two agree, and the paper's qualitative findings (EXTENSOR.md §1).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "cli/compare_run.hpp"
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

// Compiles the model with `variants` (NAME=VALUE), fails the test on any diagnostic error.
ir::Model compile(const std::vector<std::string>& variants) {
  support::SourceManager sm;
  support::DiagnosticEngine diags(sm);
  frontend::CompileOptions options;
  for (const auto& s : variants) {
    auto eq = s.find('=');
    support::FileId id = sm.add("<variant>", s);
    options.variants.push_back(
        {s.substr(0, eq), s.substr(eq + 1), support::Span{id, 0, static_cast<uint32_t>(s.size())}});
  }
  auto model = frontend::compile_file(kModel, sm, diags, options);
  INFO("diagnostics: " << diags.diagnostics().size());
  REQUIRE(model);
  REQUIRE(ir::verify(*model, diags));
  return std::move(*model);
}

ModelRun solve(const std::vector<std::string>& variants, runtime::SolverKind solver) {
  runtime::SolverOptions o;
  o.solver = solver;
  return cli::compare::solve_reference_cases(compile(variants), paper(), o, "radial");
}

const std::vector<std::string> kModel1 = {"topology=winslow"};
const std::vector<std::string> kModel2 = {"topology=garcia_elias", "layout=m2a"};

}  // namespace

TEST_CASE("every case reaches equilibrium with relax; newton agrees where it converges") {
  for (const auto& sets :
       {kModel1, kModel2, std::vector<std::string>{"topology=garcia_elias", "layout=m2b"}}) {
    ModelRun newton = solve(sets, runtime::SolverKind::newton);
    ModelRun relax = solve(sets, runtime::SolverKind::relax);
    REQUIRE(newton.results.size() == 3);
    REQUIRE(relax.results.size() == 3);
    CHECK(newton.missing.empty());
    for (size_t c = 0; c < 3; ++c) {
      INFO(sets.back() << " case " << newton.results[c].name);
      CHECK(relax.results[c].report.converged());
      CHECK(relax.results[c].report.residual < 0.25);
      if (newton.results[c].name == "III") {
        // EC alone: the interosseous junctions G hang on slack strands. newton reports them
        // as mechanisms, or wanders and stops at its cap (M2-b; docs/extensor.md); relax
        // leaves them where they start. Flips when newton learns to hold such nodes.
        CHECK_FALSE(newton.results[c].report.converged());
        continue;
      }
      CHECK(newton.results[c].report.converged());
      CHECK(newton.results[c].report.residual < 1e-6);
      for (size_t e = 0; e < newton.model.elements.size(); ++e) {
        INFO("element " << newton.model.elements[e].name);
        // Same equilibrium: tensions within a few times relax's 0.25 N residual threshold.
        CHECK(std::abs(newton.results[c].elements[e].tension -
                       relax.results[c].elements[e].tension) < 1.0);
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
  SECTION("Model 1, Case II: the offshoots AF do NOT carry the paper's 3.4 N (docs/extensor.md)") {
    // A finding the model does not reproduce: A slides distally until AF is nearly slack too.
    CHECK(f.m1_case2_ac_slack == false);
    CHECK(*m1.tension("II", "AF") < 0.5);
  }
  SECTION("Case I: BC of Model 2 carries several times AC of Model 1") {
    CHECK(f.case1_bc_over_ac == true);
    CHECK(*f.bc_ac_ratio > 2.0);
  }
  SECTION("the topology effect is largest in Case I and smallest in Case III") {
    CHECK(f.effect_order == true);
  }
}
