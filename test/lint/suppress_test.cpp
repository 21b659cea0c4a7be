// In-source suppressions and severity control of lint diagnostics.
#include <catch2/catch.hpp>

#include "support/render.hpp"
#include "test/lint/model_builder.hpp"

using sinew::ir::NodeKind;
using sinew::lint::test::tripod;
using sinew::support::Code;

TEST_CASE("allow() on the line suppresses that code only, and keeps the diagnostic") {
  auto b = tripod();
  b.node("X", {50, 50, 50}, NodeKind::free, "% sinew: allow(orphan-node)");
  b.node("Y", {60, 50, 50}, NodeKind::free, "% sinew: allow(W1014)");
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_orphan_node, true) == 2);
  CHECK(r.count(Code::lint_orphan_node) == 1);  // Y's comment names another code
  CHECK(r.warnings == 1);
}

TEST_CASE("allow() alone on a line covers the next line; allow-file() the whole file") {
  auto b = tripod();
  b.line("% sinew: allow(W1001)");
  b.node("X", {50, 50, 50});
  b.node("Y", {60, 50, 50});
  auto r = b.lint();
  CHECK(r.count(Code::lint_orphan_node, true) == 2);
  CHECK(r.count(Code::lint_orphan_node) == 1);

  b.line("% sinew: allow-file(orphan-node)");
  CHECK(b.lint().count(Code::lint_orphan_node) == 0);
}

TEST_CASE("an unknown code in a suppression is a warning with a did-you-mean") {
  auto b = tripod();
  b.line("% sinew: allow(orphan-nodes, W9999)");
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_unknown_code) == 2);
  const auto* d = r.first(Code::lint_unknown_code);
  CHECK(d->message == "unknown lint code `orphan-nodes` in suppression");
  REQUIRE(d->children.size() == 1);
  CHECK(d->children[0].message == "did you mean `orphan-node`?");
  CHECK(b.text().substr(d->primary()->span.begin, 12) == "orphan-nodes");
}

TEST_CASE("an error code cannot be allowed") {
  auto b = tripod();
  b.line("% sinew: allow(E0201)");
  CHECK(b.lint().count(Code::lint_unknown_code) == 1);
}

TEST_CASE("severity policy: -Wno- disables, -Werror= promotes a lint code") {
  auto b = tripod();
  b.node("X", {50, 50, 50});
  sinew::support::SeverityPolicy off;
  off.overrides.push_back({Code::lint_orphan_node, std::nullopt});
  CHECK(b.lint(off).diags.empty());
  sinew::support::SeverityPolicy err;
  err.overrides.push_back({Code::lint_orphan_node, sinew::support::Severity::error});
  auto r = b.lint(err);
  REQUIRE(r.diags.size() == 1);
  CHECK(r.diags[0].severity == sinew::support::Severity::error);
}

TEST_CASE("instantiation frames become notes after the rule's own notes") {
  auto b = tripod();
  auto x = b.node("band.X", {50, 50, 50});
  auto at = b.line("band = SUBMODEL_INSTANCE");
  b.m.provenance[b.m.node(x).prov.index()].frames.push_back(
      {"in instance `band`", b.m.provenance[at.index()].span});
  auto r = b.lint();
  const auto* d = r.first(Code::lint_orphan_node);
  REQUIRE(d);
  REQUIRE(!d->children.empty());
  CHECK(d->children.back().message == "in instance `band`");
  CHECK(d->children.back().span.has_value());
}

TEST_CASE("lint diagnostics render as text, JSON and SARIF") {
  auto b = tripod();
  b.node("X", {50, 50, 50}, NodeKind::free, "% sinew: allow(W1001)");
  b.node("Y", {60, 50, 50});
  sinew::support::SourceManager sm;
  sm.add("model.sinew", b.text());
  sinew::support::DiagnosticEngine engine(sm);
  sinew::lint::run(b.m, engine);
  auto ds = engine.sorted();
  std::string text = sinew::support::render_text_all(ds, sm);
  CHECK(text.find("warning[W1001]: node `Y` is not part of any element") != std::string::npos);
  CHECK(text.find("`X`") == std::string::npos);  // suppressed: not printed
  std::string json = sinew::support::render_json(ds, sm);
  CHECK(json.find("\"code\": \"W1001\"") != std::string::npos);
  CHECK(json.find("\"suppressed\": true") != std::string::npos);  // kept, flagged, as in SARIF
  CHECK(json.find("\"suppressed\": false") != std::string::npos);
  std::string sarif = sinew::support::render_sarif(ds, sm, "test");
  CHECK(sarif.find("\"suppressions\"") != std::string::npos);
  CHECK(sarif.find("orphan-node") != std::string::npos);
}
