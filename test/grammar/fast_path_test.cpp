// The scanner for plain netlist lines against the PEGTL grammar: for every input below, the
// syntax tree (every field and span) and the diagnostics are the same with and without it.
#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>

#include "grammar/syntax.hpp"
#include "test/fuzz/tree_dump.hpp"

using namespace sinew;

TEST_CASE("plain netlist lines parse the same with and without the fast path") {
  const char* inputs[] = {
      "J1 = JOINT -40.00 -40.00 0.00 0.50 /GROUNDED\n",
      "H0_0 = TENDON J0_0 J1_0 9.90 1e+009 0.50\n",
      "  A=JOINT\t1 2 3 .5\r\nB = JOINT +1 -.5 1E5 2e-3\n",
      "X = TENDON A B 9.90 1e+009 0.50",  // no newline at the end
      "X = TENDON A B 9.90 1e+009 0.50   \n\n",
      "J = JOINT 1 mm 2 3 4\n",             // a unit after a number
      "J = JOINT 1 2 3 4 m1\n",             // a name that is not a unit
      "J = JOINT 1 2 3 4 N/mm\n",           // a unit at the end
      "J = JOINT 1mm 2 3 4\n",              // a glued unit
      "J = JOINT 12abc 2 3 4\n",            // not a number
      "J = JOINT 1e 2 3 4\n",               // an exponent without digits
      "J = JOINT 5. 2 3 4\n",               // a dot without digits
      "J = JOINT 1.5.3 2 3 4\n",            // two dots
      "J = JOINT - 1 2 3\n",                // a lone sign
      "J = JOINT 1 2 3 4/GROUNDED\n",       // no blank before a flag
      "J = JOINT 1 2 3 4 / GROUNDED\n",     // a slash without a name
      "J = JOINT 1 2 3 4 /\n",              // a slash at the end
      "J = JOINT(1, 2, 3) 4\n",             // no blank after the kind
      "J = JOINT (1, 2, 3) 4\n",            // a tuple
      "E = TENDON A B L K R law=toe(1)\n",  // a keyword argument
      "E = TENDON A B L K R law =x\n",      // a keyword argument with a blank
      "E = TENDON A[1] B.c 1 2 3\n",        // an index and a member
      "E = TENDON f(A) B 1 2 3\n",          // a call
      "E = TENDON true B 1 2 3\n",          // a boolean
      "E = TENDON report B 1 2 3\n",        // a command word as a name
      "E = TENDON \"s\" B 1 2 3\n",         // a string
      "J = JOINT 1 2 3 4 % a comment\n",
      "J = JOINT 1 2 3 4; K = JOINT 5 6 7 8\n",
      "J[3] = JOINT 1 2 3 4\n",
      "r.A = JOINT 1 2 3 4\n",
      "J == JOINT 1 2 3 4\n",
      "J = = JOINT 1 2 3 4\n",
      "J = 3 4\n",
      "let = JOINT 1 2 3 4\n",
      "for = JOINT 1 2 3 4\n",
      "format = JOINT 1 2 3 4\n",
      "J = JOINT\n",
      "J =\n",
      "for i in 1..3 {\n  J[i] = JOINT i 0 0 1\n  K = JOINT 1 2 3 4\n}\n",
      "if true {\nA = JOINT 1 2 3 4\n} else {\nA = JOINT 5 6 7 8\n}\n",
      "A = JOINT 1 2 3 4\n}\nB = JOINT 1 2 3 4 }\n",
      "A = JOINT 1 2 3 4 caf\xC3\xA9\n",
      "A = JOINT 1 2 3 1e999\n",
      "J = JOINT 1 2 3 4 /GROUNDED /HINGE axis=(0, 0, 1)\n",
  };
  for (const char* text : inputs) {
    INFO(text);
    CHECK(fuzz::fast_path_mismatch(text).empty());
  }
}

TEST_CASE("the fast path keeps the first and the last statement of a generated netlist") {
  std::string text;
  for (int i = 0; i < 50; ++i) {
    text += "J" + std::to_string(i) + " = JOINT " + std::to_string(i) + ".00 -1.50 0 0.5" +
            (i % 7 == 0 ? " /GROUNDED\n" : "\n");
    if (i > 0)
      text += "T" + std::to_string(i) + " = TENDON J" + std::to_string(i - 1) + " J" +
              std::to_string(i) + " 9.90 1e+009 0.50\n";
  }
  CHECK(fuzz::fast_path_mismatch(text).empty());
  CHECK(fuzz::parse_dump(text, true).rfind("1 0 ", 0) == 0);  // parsed, no error
}

TEST_CASE("number literals get the value std::from_chars reads from their text") {
  const std::string text =
      "J = JOINT 9.90 1e+009 0.1 -0.3 0.50 +2.5 -0.00 .5 123456789012345 1234567890123456 "
      "0.000000000000000000001 1e22 1e23 4.35e-7 17.125e+3 2E-22 99999999999999.9\n";
  support::SourceManager sm;
  support::DiagnosticEngine diags(sm);
  syntax::File file;
  REQUIRE(grammar::parse(sm.add("t.sinew", text), sm, diags, file));
  REQUIRE(file.stmts.size() == 1);
  REQUIRE(file.stmts[0].args.size() == 17);
  for (const auto& a : file.stmts[0].args) {
    const syntax::Expr& e = *a.value;
    INFO(e.text);
    double want = 0;
    const char* first = e.text.data() + (e.text[0] == '+' ? 1 : 0);
    std::from_chars(first, e.text.data() + e.text.size(), want);
    CHECK(e.number_state == syntax::NumberState::ok);
    CHECK(std::signbit(e.number) == std::signbit(want));
    CHECK(e.number == want);
  }
}
