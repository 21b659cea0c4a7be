// --param lists, ranges and distributions, --shard, and their diagnostics.
#include <catch2/catch.hpp>

#include "batch/batch_params.hpp"

using namespace sinew;
using namespace sinew::cli::batch;

namespace {

struct Parsed {
  std::optional<ParamAxis> axis;
  std::vector<support::Diagnostic> diags;
  std::string text;
};

Parsed parse(const std::string& text) {
  support::SourceManager sm;
  support::DiagnosticEngine diags(sm);
  auto id = sm.add("<command line>", text);
  Parsed p;
  p.text = text;
  p.axis = parse_param(text, support::Span{id, 0, static_cast<uint32_t>(text.size())}, diags);
  p.diags = diags.diagnostics();
  return p;
}

// The text under the primary caret of the first diagnostic.
std::string caret(const Parsed& p) {
  const auto* l = p.diags.at(0).primary();
  return p.text.substr(l->span.begin, l->span.end - l->span.begin);
}

}  // namespace

TEST_CASE("a list keeps its values and unit", "[batch][param]") {
  auto p = parse("L=10mm, 12.5mm,15 mm");
  REQUIRE(p.axis);
  CHECK(p.axis->name == "L");
  CHECK(p.axis->unit == "mm");
  CHECK(p.axis->values == std::vector<double>{10, 12.5, 15});
  CHECK(p.axis->column() == "L_mm");
  auto n = parse("n=1,2,3");
  REQUIRE(n.axis);
  CHECK(n.axis->unit.empty());
  CHECK(n.axis->column() == "n");
}

TEST_CASE("a range gives COUNT values with both ends", "[batch][param]") {
  auto p = parse("L=10mm:20mm:5");
  REQUIRE(p.axis);
  CHECK(p.axis->values == std::vector<double>{10, 12.5, 15, 17.5, 20});
  auto one = parse("k=2N/mm:3N/mm:1");
  REQUIRE(one.axis);
  CHECK(one.axis->unit == "N/mm");
  CHECK(one.axis->values == std::vector<double>{2});
  auto down = parse("x=1:0:3");
  REQUIRE(down.axis);
  CHECK(down.axis->values == std::vector<double>{1, 0.5, 0});
}

TEST_CASE("distributions", "[batch][param]") {
  auto u = parse("x=uniform(1,2)");
  REQUIRE(u.axis);
  CHECK(u.axis->dist == Dist::uniform);
  CHECK(u.axis->a == 1);
  CHECK(u.axis->b == 2);
  auto n = parse("E = normal(1000 MPa, 50 MPa)");
  REQUIRE(n.axis);
  CHECK(n.axis->dist == Dist::normal);
  CHECK(n.axis->unit == "MPa");
  CHECK(n.axis->name == "E");
}

TEST_CASE("malformed params are E0020 with a caret on the culprit", "[batch][param]") {
  auto mixed = parse("L=10mm,12cm");
  CHECK_FALSE(mixed.axis);
  REQUIRE(mixed.diags.size() == 1);
  CHECK(mixed.diags[0].code == support::Code::bad_batch_param);
  CHECK(caret(mixed) == "12cm");

  auto word = parse("L=10mm,abc");
  CHECK_FALSE(word.axis);
  CHECK(caret(word) == "abc");

  auto count = parse("L=1mm:2mm:0");
  CHECK_FALSE(count.axis);
  CHECK(caret(count) == "0");

  auto dist = parse("x=gauss(1,2)");
  CHECK_FALSE(dist.axis);
  CHECK(caret(dist) == "gauss");

  auto empty_interval = parse("x=uniform(2,1)");
  CHECK_FALSE(empty_interval.axis);
  auto sd = parse("x=normal(2,0)");
  CHECK_FALSE(sd.axis);
  auto noeq = parse("L");
  CHECK_FALSE(noeq.axis);
  auto nothing = parse("L=");
  CHECK_FALSE(nothing.axis);
  auto parts = parse("L=1:2");
  CHECK_FALSE(parts.axis);
  for (const auto* p : {&empty_interval, &sd, &noeq, &nothing, &parts}) {
    REQUIRE(p->diags.size() == 1);
    CHECK(p->diags[0].code == support::Code::bad_batch_param);
  }
}

TEST_CASE("quantities refuse what is not a plain decimal number", "[batch][param]") {
  CHECK(parse_quantity("1e3 N")->value == 1000);
  CHECK(parse_quantity("-2.5mm")->unit == "mm");
  CHECK_FALSE(parse_quantity("nan"));
  CHECK_FALSE(parse_quantity("inf mm"));
  CHECK_FALSE(parse_quantity("0x10"));
  CHECK_FALSE(parse_quantity("2*L"));
  CHECK_FALSE(parse_quantity(""));
}

TEST_CASE("shards are K/N with 0 <= K < N", "[batch][shard]") {
  support::SourceManager sm;
  support::DiagnosticEngine diags(sm);
  auto id = sm.add("<command line>", "x");
  support::Span span{id, 0, 1};
  auto s = parse_shard("2/4", span, diags);
  REQUIRE(s);
  CHECK(s->selects(2));
  CHECK(s->selects(6));
  CHECK_FALSE(s->selects(3));
  CHECK_FALSE(parse_shard("4/4", span, diags));
  CHECK_FALSE(parse_shard("1/0", span, diags));
  CHECK_FALSE(parse_shard("a/b", span, diags));
  CHECK_FALSE(parse_shard("3", span, diags));
  CHECK(diags.error_count() == 4);
  // Every run is in exactly one shard.
  for (size_t run = 0; run < 20; ++run) {
    int in = 0;
    for (size_t k = 0; k < 3; ++k) in += Shard{k, 3}.selects(run);
    CHECK(in == 1);
  }
}
