#include "support/diagnostics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

using namespace sinew::support;

TEST_CASE("every code is unique, well formed and found by code and name") {
  std::vector<std::string> seen;
  for (const auto& c : all_codes()) {
    CHECK(c.code.size() == 5);
    CHECK(std::find(seen.begin(), seen.end(), c.code) == seen.end());
    seen.emplace_back(c.code);
    CHECK(find_code(c.code) == c.id);
    CHECK(find_code(c.name) == c.id);
    CHECK_FALSE(c.summary.empty());
  }
  CHECK_FALSE(find_code("E9999"));
}

TEST_CASE("diagnostics sort by file and offset and count by severity") {
  SourceManager sm;
  FileId f = sm.add("m.sinew", "0123456789");
  DiagnosticEngine e(sm);
  e.emit(Code::unknown_joint, {f, 5, 6}, "second");
  e.emit(Code::duplicate_name, {f, 1, 2}, "first");
  auto s = e.sorted();
  REQUIRE(s.size() == 2);
  CHECK(s[0].message == "first");
  CHECK(e.error_count() == 2);
}

TEST_CASE("severity policy disables, promotes and -Werror turns warnings into errors") {
  SourceManager sm;
  FileId f = sm.add("m.sinew", "x");
  DiagnosticEngine e(sm);
  SeverityPolicy p;
  p.overrides.push_back({Code::unknown_joint, std::nullopt});
  p.overrides.push_back({Code::duplicate_name, Severity::warning});
  p.warnings_as_errors = false;
  e.set_policy(p);
  e.emit(Code::unknown_joint, {f, 0, 1}, "dropped");
  e.emit(Code::duplicate_name, {f, 0, 1}, "now a warning");
  CHECK(e.diagnostics().size() == 1);
  CHECK(e.warning_count() == 1);
  CHECK(e.error_count() == 0);
  p.warnings_as_errors = true;
  e.set_policy(p);
  e.emit(Code::duplicate_name, {f, 0, 1}, "error again");
  CHECK(e.error_count() == 1);
}

TEST_CASE("context frames become trailing notes") {
  SourceManager sm;
  FileId f = sm.add("m.sinew", "abc");
  DiagnosticEngine e(sm);
  {
    ContextScope scope(e, {Severity::note, "in loop `i = 3`", Span{f, 0, 1}});
    e.emit(Code::unknown_joint, {f, 1, 2}, "x").help("did you mean `J12`?");
  }
  e.emit(Code::unknown_joint, {f, 1, 2}, "y");
  REQUIRE(e.diagnostics()[0].children.size() == 2);
  CHECK(e.diagnostics()[0].children[1].message == "in loop `i = 3`");
  CHECK(e.diagnostics()[1].children.empty());
}

TEST_CASE("the same diagnostic reached again through a loop is folded into the first") {
  SourceManager sm;
  FileId f = sm.add("m.sinew", "for i in 1..5 {\n  T[i] = TENDON A B 9 k 0.5\n}\n");
  DiagnosticEngine e(sm);
  for (int i = 1; i <= 5; ++i) {
    ContextScope scope(e, {Severity::note, fmt::format("in loop `i = {}`", i), Span{f, 0, 3}});
    e.emit(Code::unknown_joint, {f, 16, 17}, "same").help("h");
  }
  e.emit(Code::unknown_joint, {f, 18, 19}, "same");   // elsewhere: its own diagnostic
  e.emit(Code::unknown_joint, {f, 16, 17}, "other");  // another message: its own too
  REQUIRE(e.diagnostics().size() == 3);
  CHECK(e.error_count() == 3);
  const auto& kids = e.diagnostics()[0].children;
  REQUIRE(kids.size() == 3);  // help, the fold note, then the frame
  CHECK(kids[1].message ==
        "reported once: the same error here 4 more times (in loop `i = 2`; in loop `i = 3`; in "
        "loop `i = 4`; ...)");
  CHECK_FALSE(kids[1].span);
  CHECK(kids[2].message == "in loop `i = 1`");
  e.clear();
  e.emit(Code::unknown_joint, {f, 16, 17}, "same");
  CHECK(e.diagnostics()[0].children.empty());  // clear() forgets what was folded
}

TEST_CASE("the same statement's error in every instance is folded; another value is not") {
  SourceManager sm;
  FileId f = sm.add("m.sinew", "submodel Leaf(A) {\n  T = TENDON A Y 10 k 0.5\n}\n");
  DiagnosticEngine e(sm);
  for (const char* inst : {"l[0]", "l[1]", "side.l[2]"}) {
    ContextScope scope(e, {Severity::note, fmt::format("in instance `{}` of `Leaf`", inst),
                           Span{f, 0, 3}});
    e.emit(Code::unknown_joint, {f, 34, 35}, fmt::format("unknown joint `{}.Y`", inst))
        .help(fmt::format("did you mean `{}.X`?", inst));
  }
  // Not the same mistake: a number with a dot, and a different name, at the same place.
  e.emit(Code::unknown_joint, {f, 34, 35}, "unknown joint `1.5`");
  e.emit(Code::unknown_joint, {f, 34, 35}, "unknown joint `2.5`");
  e.emit(Code::unknown_joint, {f, 34, 35}, "unknown joint `l[0].Z`");
  REQUIRE(e.diagnostics().size() == 4);
  CHECK(e.diagnostics()[0].message == "unknown joint `l[0].Y`");
  const auto& kids = e.diagnostics()[0].children;
  REQUIRE(kids.size() == 3);  // help, the fold note, the frame
  CHECK(kids[1].message ==
        "reported once: the same error here 2 more times (in instance `l[1]` of `Leaf`; in "
        "instance `side.l[2]` of `Leaf`)");
  CHECK(e.diagnostics()[1].message == "unknown joint `1.5`");
  CHECK(e.diagnostics()[2].message == "unknown joint `2.5`");
  CHECK(e.diagnostics()[3].message == "unknown joint `l[0].Z`");
}

TEST_CASE("closest_name suggests near misses only") {
  CHECK(closest_name("J13", {"J12", "K99", "Joint"}) == std::optional<std::string>("J12"));
  CHECK_FALSE(closest_name("zzz", {"J12", "A"}));
  CHECK_FALSE(closest_name("D", {"A", "B", "C"}));      // nothing of the name is kept
  CHECK_FALSE(closest_name("J4", {"J1", "J2", "J3"}));  // three equally close: no guess
  CHECK(closest_name("J4", {"J1", "J1", "K7"}) == std::optional<std::string>("J1"));  // one name
  CHECK_FALSE(closest_name("radial.G", {"radial.F", "radial.GC"}));  // a tie: no guess
  CHECK(closest_name("E0O01", {"E0101", "E0001", "E0201"}) == std::optional<std::string>("E0001"));
  CHECK(closest_name("radail.G", {"radial.G", "ulnar.G"}) ==
        std::optional<std::string>("radial.G"));

  CHECK(edit_distance("kitten", "sitting") == 3);
}

TEST_CASE("closest_name knows transpositions and case") {
  const std::vector<std::string> muscles{"FDP", "FDS", "EDC", "DIP", "PIP", "MCP"};
  CHECK(closest_name("FPD", muscles) == std::optional<std::string>("FDP"));
  CHECK(closest_name("DPI", muscles) == std::optional<std::string>("DIP"));
  CHECK(closest_name("nrom", {"norm", "min", "max"}) == std::optional<std::string>("norm"));
  CHECK(closest_name("CB", {"BC", "AC", "AB"}) == std::optional<std::string>("BC"));
  CHECK(closest_name("c", {"A", "B", "C"}) == std::optional<std::string>("C"));
  CHECK(closest_name("n", {"N", "m"}) == std::optional<std::string>("N"));
  // A case-only match beats an edit: `fdp` is `FDP`, not `fdr`.
  CHECK(closest_name("fdp", {"fdr", "FDP"}) == std::optional<std::string>("FDP"));
  CHECK_FALSE(closest_name("x", {"y", "z"}));  // a one-letter name has no near miss but case
  CHECK(edit_distance("FPD", "FDP") == 1);
  CHECK(edit_distance("ab", "ba") == 1);
  CHECK(edit_distance("abc", "ca") == 3);  // optimal string alignment, not full Damerau
}

// closest_name's banded, early-stopping distance agrees with the full one: over random pairs
// of a small alphabet (many near misses, transpositions, case-only twins), a single candidate
// is suggested exactly when the full edit distance is within the name's limit.
TEST_CASE("closest_name's bounded distance matches edit_distance") {
  std::mt19937 rng(20261217);
  const std::string alphabet = "abAB.";
  auto random_name = [&](size_t n) {
    std::string s;
    for (size_t i = 0; i < n; ++i) s += alphabet[rng() % alphabet.size()];
    return s;
  };
  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  int suggested = 0;
  for (int k = 0; k < 20000; ++k) {
    const std::string a = random_name(1 + rng() % 12);
    std::string b = k % 3 == 0 ? a : random_name(1 + rng() % 12);
    if (k % 3 == 0 && !b.empty()) b[rng() % b.size()] = alphabet[rng() % alphabet.size()];
    if (a == b) continue;
    size_t limit = std::clamp<size_t>(a.size() / 3, 1, 3);
    if (limit >= a.size()) limit = a.size() - 1;
    const bool want = lower(a) == lower(b) || edit_distance(a, b) <= limit;
    CAPTURE(a, b, edit_distance(a, b), limit);
    CHECK(closest_name(a, {b}).has_value() == want);
    suggested += want;
  }
  CHECK(suggested > 1000);  // the family does have near misses
}
