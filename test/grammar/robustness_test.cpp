// Bad input never crashes the parser: binary bytes, huge lines, deep nesting, many statements.
#include <catch2/catch.hpp>
#include <string>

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
  bool has(support::Code c) const {
    for (const auto& d : diags.diagnostics())
      if (d.code == c) return true;
    return false;
  }
};
}  // namespace

TEST_CASE("invalid UTF-8 and control bytes are E0101, other lines still parse") {
  Parsed p("A = JOINT 0 0 0 1\n\xC3\x28 oops\nB = JOINT 0 0 0 1 % caf\xC3\xA9 is fine\n\x01\x02\n");
  CHECK(p.has(support::Code::invalid_utf8));
  CHECK(p.diags.error_count() == 2);
  CHECK(p.file.stmts.size() == 2);
}

TEST_CASE("a NUL-filled binary blob gives diagnostics, not a crash") {
  std::string blob;
  for (int i = 0; i < 4096; ++i) blob += static_cast<char>((i * 7919) % 256);
  Parsed p(blob);
  CHECK_FALSE(p.ok);
  CHECK(p.diags.error_count() > 0);
}

TEST_CASE("deep nesting is a syntax error, not a stack overflow") {
  Parsed parens("let x = " + std::string(100000, '(') + "1" + std::string(100000, ')') + "\n");
  CHECK_FALSE(parens.ok);
  Parsed negs("let x = " + std::string(100000, '-') + "1\n");
  CHECK_FALSE(negs.ok);
  std::string blocks;
  for (int i = 0; i < 200; ++i) blocks += "if true {\n";
  for (int i = 0; i < 200; ++i) blocks += "}\n";
  Parsed b(blocks);
  CHECK_FALSE(b.ok);
}

TEST_CASE("a 100 MB line is handled in one pass") {
  std::string line = "A = JOINT 0 0 0 1 % " + std::string(100u << 20, 'x') + "\n";
  Parsed comment(std::move(line));
  CHECK(comment.ok);
  CHECK(comment.file.stmts.size() == 1);
  Parsed garbage(std::string(10u << 20, 'a') + " junk\n");
  CHECK_FALSE(garbage.ok);
  CHECK(garbage.diags.error_count() == 1);
}

// 10^6 statements are the compile benchmark's (bench/); here 10^5 keep the debug suite quick.
TEST_CASE("10^5 statements parse") {
  std::string text;
  text.reserve(6u << 20);
  for (int i = 0; i < 100000; ++i) text += "J" + std::to_string(i) + " = JOINT 1 2 3 0.5\n";
  Parsed p(std::move(text));
  CHECK(p.ok);
  CHECK(p.file.stmts.size() == 100000);
}

// Issue 14: a left-deep chain of 6000 `+` overflowed the stack of the passes after the parser.
TEST_CASE("a chain of 10^5 operators is one syntax error with a caret") {
  std::string text = "let x = 1";
  for (int i = 0; i < 100000; ++i) text += "+1";
  Parsed p(text + "\nA = JOINT 0 0 0 1\n");
  CHECK_FALSE(p.ok);
  REQUIRE(p.diags.error_count() == 1);
  const auto& d = p.diags.diagnostics().front();
  CHECK(d.code == support::Code::syntax_error);
  REQUIRE_FALSE(d.labels.empty());
  CHECK(d.labels[0].span.begin == 9 + 2 * 256);  // the 257th `+`
  CHECK(p.file.stmts.size() == 1);                // the statement after it still parses
}

TEST_CASE("indexes and members count toward the operator limit") {
  std::string index = "let x = a";
  for (int i = 0; i < 2000; ++i) index += "[0]";
  Parsed p(index + "\n");
  CHECK(p.has(support::Code::syntax_error));
  std::string member = "A = JOINT 0 0 0 1 /HINGE axis=a";
  for (int i = 0; i < 2000; ++i) member += ".b";
  Parsed q(member + "\n");
  CHECK(q.has(support::Code::syntax_error));
}

TEST_CASE("65,500 nested blocks: one error, a tree no deeper than the limit") {
  const int depth = 65500;
  std::string text;
  for (int i = 0; i < depth; ++i) text += (i % 2 ? "for i in 1..2 {\n" : "if true {\n} else {\n");
  text += "A = JOINT 0 0 0 1\n";
  for (int i = 0; i < depth; ++i) text += "}\n";
  text += "B = JOINT 0 0 0 1\n";
  Parsed p(std::move(text));
  CHECK_FALSE(p.ok);
  CHECK(p.diags.error_count() == 1);
  REQUIRE(p.file.stmts.size() == 2);  // the outer block and B: every `}` matched its block
  int levels = 0;
  for (const syntax::Stmt* s = &p.file.stmts[0]; s; ++levels) {
    const auto& body = s->has_else ? s->else_body : s->body;
    s = (!body.empty() && body[0].kind != syntax::StmtKind::decl) ? &body[0] : nullptr;
  }
  CHECK(levels == syntax::kMaxBlockDepth);
}

TEST_CASE("a byte-order mark at the start is not text") {
  Parsed p(
      "\xEF\xBB\xBF"
      "A = JOINT 0 0 0 1\nB = JOINT 1 0 0 1\n");
  for (const auto& d : p.diags.diagnostics())
    UNSCOPED_INFO(d.message << " at " << d.labels.at(0).span.begin);
  CHECK(p.ok);
  CHECK(p.file.stmts.size() == 2);
  Parsed inside(
      "A = JOINT 0 0 0 1\n\xEF\xBB\xBF"
      "B = JOINT 1 0 0 1\n");
  CHECK_FALSE(inside.ok);  // only a leading one is a mark; elsewhere it is a stray character
}
