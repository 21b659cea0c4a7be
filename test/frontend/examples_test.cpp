// Each examples/language model compiles to the same IR as its longhand legacy twin.
#include <catch2/catch.hpp>

#include "test/frontend/helpers.hpp"

using namespace sinew;

namespace {
std::optional<ir::Model> load(support::SourceManager& sm, support::DiagnosticEngine& d,
                              const std::string& name, const frontend::CompileOptions& opt = {}) {
  return frontend::compile_file(std::string(SINEW_SOURCE_DIR) + "/examples/language/" + name, sm, d,
                                opt);
}

void require_same_network(const ir::Model& a, const ir::Model& b) {
  REQUIRE(a.nodes.size() == b.nodes.size());
  REQUIRE(a.elements.size() == b.elements.size());
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    INFO("node " << a.nodes[i].name << " / " << b.nodes[i].name);
    CHECK(a.nodes[i].kind == b.nodes[i].kind);
    CHECK(a.nodes[i].radius == Approx(b.nodes[i].radius));
    for (int k = 0; k < 3; ++k)
      CHECK(a.nodes[i].position[k] == Approx(b.nodes[i].position[k]).margin(1e-12));
  }
  for (size_t i = 0; i < a.elements.size(); ++i) {
    const auto& x = a.elements[i];
    const auto& y = b.elements[i];
    INFO("element " << x.name << " / " << y.name);
    CHECK(x.kind == y.kind);
    CHECK(x.law.kind == y.law.kind);
    CHECK(x.rest_length == Approx(y.rest_length));
    CHECK(x.modulus == Approx(y.modulus));
    CHECK(x.radius == Approx(y.radius));
    CHECK(x.law.ea == Approx(y.law.ea));
    REQUIRE(x.path.size() == y.path.size());
    for (size_t k = 0; k < x.path.size(); ++k) CHECK(x.path[k] == y.path[k]);
  }
}

void check_twins(const std::string& model, const std::string& legacy) {
  support::SourceManager sm;
  support::DiagnosticEngine d(sm);
  auto a = load(sm, d, model);
  auto b = load(sm, d, legacy);
  INFO(support::render_text_all(d.sorted(), sm));
  REQUIRE(a);
  REQUIRE(b);
  require_same_network(*a, *b);
}
}  // namespace

TEST_CASE("chain.sinew (a loop) equals its longhand twin") {
  check_twins("chain.sinew", "chain_legacy.sinew");
}

TEST_CASE("mirror.sinew (written once, mirrored) equals its longhand twin") {
  check_twins("mirror.sinew", "mirror_legacy.sinew");
}

TEST_CASE("cases_variants.sinew equals its twin; variants and cases are recorded") {
  check_twins("cases_variants.sinew", "cases_variants_legacy.sinew");
  support::SourceManager sm;
  support::DiagnosticEngine d(sm);
  auto w = load(sm, d, "cases_variants.sinew");
  REQUIRE(w);
  CHECK(w->cases.size() == 3);
  CHECK(w->reports.size() == 3);
  frontend::CompileOptions opt;
  opt.variants.push_back({"topology", "garcia_elias", {}});
  auto g = load(sm, d, "cases_variants.sinew", opt);
  REQUIRE(g);
  CHECK(g->elements.size() == w->elements.size() + 3);
  CHECK(g->variants.at(0).choices == std::vector<std::string>{"winslow", "garcia_elias"});
}

TEST_CASE("the chain's params change the IR through --set") {
  support::SourceManager sm;
  support::DiagnosticEngine d(sm);
  frontend::CompileOptions opt;
  opt.sets.push_back({"n", "8", {}});
  auto m = load(sm, d, "chain.sinew", opt);
  REQUIRE(m);
  CHECK(m->nodes.size() == 9);
  CHECK(m->elements.size() == 8);
}
