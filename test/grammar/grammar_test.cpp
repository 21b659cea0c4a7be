// The grammar on its own: statement shapes, spans, recovery.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "grammar/syntax.hpp"

using namespace sinew;

namespace {
struct Parsed {
  support::SourceManager sm;
  support::DiagnosticEngine diags{sm};
  syntax::File file;
  bool ok = false;
  explicit Parsed(std::string text) {
    auto id = sm.add("t.sinew", std::move(text));
    ok = grammar::parse(id, sm, diags, file);
  }
  std::string_view text_of(support::Span s) const {
    return sm.file(s.file).text().substr(s.begin, s.end - s.begin);
  }
};
}  // namespace

TEST_CASE("every statement line of the seed paper's text box parses") {
  // The paper's text box, copied verbatim into the project (test/grammar/data/README.md).
  std::ifstream in(std::string(SINEW_SOURCE_DIR) + "/test/grammar/data/seed_text_box.txt");
  REQUIRE(in);
  std::string line;
  int statements = 0;
  while (std::getline(in, line)) {
    bool is_statement = line.find(" = JOINT ") != std::string::npos ||
                        line.find(" = BONE ") != std::string::npos ||
                        line.find(" = MUSCLE ") != std::string::npos ||
                        line.find(" = TENDON ") != std::string::npos ||
                        line.find(" = PULLEY ") != std::string::npos ||
                        line.find(" = LIGAMENT ") != std::string::npos ||
                        line.rfind(" % JOINT", 0) == 0 || line.rfind("% LINK", 0) == 0;
    if (!is_statement) continue;
    Parsed p(line + "\n");
    INFO(line);
    CHECK(p.ok);
    CHECK(p.diags.error_count() == 0);
    statements += static_cast<int>(p.file.stmts.size());
  }
  CHECK(statements == 10);  // 5 joints and 5 links; the two comment lines hold no statement
}

TEST_CASE("a legacy line becomes a declaration with spans") {
  Parsed p("J8 = MUSCLE J8 J15 60.00 1e+009 2.00 % comment\n");
  REQUIRE(p.ok);
  REQUIRE(p.file.stmts.size() == 1);
  const auto& s = p.file.stmts[0];
  CHECK(s.kind == syntax::StmtKind::decl);
  CHECK(s.head == "MUSCLE");
  CHECK(p.text_of(s.target->span) == "J8");
  REQUIRE(s.args.size() == 5);
  CHECK(s.args[1].value->kind == syntax::ExprKind::name);
  CHECK(s.args[3].value->kind == syntax::ExprKind::number);
  CHECK(s.args[3].value->text == "1e+009");
  CHECK(p.text_of(s.args[4].span) == "2.00");
  CHECK(p.text_of(s.span) == "J8 = MUSCLE J8 J15 60.00 1e+009 2.00");
}

TEST_CASE("numbers take units and signs; flags and keyword arguments") {
  Parsed p("A = JOINT -40.00 3 mm (1 + 2) .5 axis=(0, 0, 1) /HINGE\n");
  INFO(p.diags.error_count());
  REQUIRE(p.ok);
  const auto& a = p.file.stmts[0].args;
  REQUIRE(a.size() == 6);
  CHECK(a[0].value->text == "-40.00");
  CHECK(a[1].value->unit == "mm");
  CHECK(a[2].value->kind == syntax::ExprKind::binary);
  CHECK(a[3].value->text == ".5");
  CHECK(a[4].key == "axis");
  CHECK(a[4].value->kind == syntax::ExprKind::tuple);
  CHECK(a[5].is_flag);
  CHECK(a[5].key == "HINGE");
}

TEST_CASE("expression precedence: * before +, left to right") {
  Parsed p("let x = 1 + 2 * 3 - 4\n");
  REQUIRE(p.ok);
  const auto& e = *p.file.stmts[0].value;
  REQUIRE(e.kind == syntax::ExprKind::binary);
  CHECK(e.text == "-");
  CHECK(e.operands[0]->text == "+");
  CHECK(e.operands[0]->operands[1]->text == "*");
}

TEST_CASE("blocks nest and close; else attaches to if") {
  Parsed p("for i in 1..3 {\n  if i == 2 {\n    let a = 1\n  } else {\n    let b = 2\n  }\n}\n");
  REQUIRE(p.ok);
  REQUIRE(p.file.stmts.size() == 1);
  const auto& f = p.file.stmts[0];
  CHECK(f.kind == syntax::StmtKind::for_loop);
  REQUIRE(f.body.size() == 1);
  CHECK(f.body[0].kind == syntax::StmtKind::if_block);
  CHECK(f.body[0].body.size() == 1);
  CHECK(f.body[0].else_body.size() == 1);
}

TEST_CASE("else if nests an if in the else branch, closed by the same brace") {
  Parsed p(
      "if a {\n  let x = 1\n} else if b {\n  let y = 2\n} else if c {\n  let z = 3\n"
      "} else {\n  let w = 4\n}\nlet after = 5\n");
  REQUIRE(p.ok);
  REQUIRE(p.file.stmts.size() == 2);  // the chain, then `after` at top level
  const auto& outer = p.file.stmts[0];
  CHECK(outer.kind == syntax::StmtKind::if_block);
  CHECK(outer.body.size() == 1);
  REQUIRE(outer.else_body.size() == 1);
  const auto& second = outer.else_body[0];
  CHECK(second.kind == syntax::StmtKind::if_block);
  REQUIRE(second.else_body.size() == 1);
  const auto& third = second.else_body[0];
  CHECK(third.kind == syntax::StmtKind::if_block);
  CHECK(third.body.size() == 1);
  CHECK(third.else_body.size() == 1);
  CHECK(p.file.stmts[1].kind == syntax::StmtKind::let);
  Parsed unclosed("if a {\n} else if b {\n  let y = 2\n");
  CHECK_FALSE(unclosed.ok);
  Parsed on_loop("for i in 1..2 {\n} else if b {\n}\n");
  CHECK_FALSE(on_loop.ok);
}

TEST_CASE("one-line blocks and ; separators") {
  Parsed p("for i in 1..2 { J[i] = JOINT 0 0 0 1; K[i] = JOINT 1 1 1 1 }\n");
  REQUIRE(p.ok);
  REQUIRE(p.file.stmts.size() == 1);
  CHECK(p.file.stmts[0].body.size() == 2);
  CHECK(p.file.stmts[0].body[0].target->kind == syntax::ExprKind::index);
}

TEST_CASE("syntax errors: one per bad line, parsing resumes on the next") {
  Parsed p("A = JOINT 1 2 3 4\nB = JOINT 1 2 3 4x\nC = JOINT (1, 2\nD = JOINT 1 2 3 4\n");
  CHECK_FALSE(p.ok);
  CHECK(p.diags.error_count() == 2);
  CHECK(p.file.stmts.size() == 2);  // A and D
}

TEST_CASE("unbalanced braces are reported") {
  Parsed open("for i in 1..2 {\nlet a = 1\n");
  CHECK_FALSE(open.ok);
  CHECK(open.diags.error_count() == 1);
  Parsed close("let a = 1\n}\n");
  CHECK_FALSE(close.ok);
  Parsed stray_else("let a = 1\nfor i in 1..2 {\n} else {\n}\n");
  CHECK_FALSE(stray_else.ok);
}

TEST_CASE("the error message names what was expected") {
  Parsed p("A = JOINT 0 0 0 1\nB JOINT 1 0 0 1\n");
  REQUIRE(p.diags.diagnostics().size() == 1);
  const auto& d = p.diags.diagnostics()[0];
  CHECK(d.message == "unexpected `JOINT`");
  CHECK(d.labels[0].text.find("`=`") != std::string::npos);
  CHECK(p.text_of(d.labels[0].span) == "JOINT");
}

TEST_CASE("a character outside ASCII is reported whole, its span covering the code point") {
  // `é` (U+00E9, 2 bytes), `€` (U+20AC, 3 bytes), `𝑥` (U+1D465, 4 bytes) where a name belongs.
  for (std::string ch : {"\xC3\xA9", "\xE2\x82\xAC", "\xF0\x9D\x91\xA5"}) {
    Parsed p("A = JOINT 1 0 0 1\nT = TENDON A " + ch + " 10 1e9 0.5\n");
    INFO(ch);
    REQUIRE(p.diags.diagnostics().size() == 1);
    const auto& d = p.diags.diagnostics()[0];
    CHECK(d.code == support::Code::syntax_error);
    CHECK(d.message == "unexpected `" + ch + "`");
    CHECK(p.text_of(d.labels[0].span) == ch);
  }
}
