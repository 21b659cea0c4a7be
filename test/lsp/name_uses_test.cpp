// engine/name_uses through DocumentIndex: references follow the language's scopes, members
// resolve through instances and mirrors, keyword arguments are not names.
#include <catch2/catch.hpp>
#include <memory>
#include <string>
#include <vector>

#include "engine/document_index.hpp"

using namespace sinew::engine;

namespace {

struct Indexed {
  std::string text;
  DocumentStore store;
  CheckedDocument checked;
  std::unique_ptr<DocumentIndex> index;

  explicit Indexed(std::string model) : text(std::move(model)) {
    store.open("/nonexistent/uses/m.sinew", text, 1);
    checked = check_document(store, "/nonexistent/uses/m.sinew");
    index = std::make_unique<DocumentIndex>(checked);
  }

  // The byte offset of the `nth` (0-based) `word` standing alone (not inside a longer name).
  uint32_t at(std::string_view word, int nth = 0) const {
    auto ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    for (size_t p = text.find(word); p != std::string::npos; p = text.find(word, p + 1)) {
      bool alone = (p == 0 || !ident(text[p - 1])) &&
                   (p + word.size() >= text.size() || !ident(text[p + word.size()]));
      if (alone && nth-- == 0) return static_cast<uint32_t>(p);
    }
    FAIL("no " << nth << "th `" << word << "`");
    return 0;
  }

  // The references of what the identifier at `offset` names, as "line:column" strings.
  std::vector<std::string> refs(uint32_t offset) const {
    std::vector<std::string> out;
    for (const NameDef* d : index->defs_at(checked.file, offset))
      for (const auto& s : index->references(*d)) {
        auto lc = checked.session->sources().file(s.file).line_col(s.begin);
        out.push_back(std::to_string(lc.line) + ":" + std::to_string(lc.column));
      }
    return out;
  }
  std::vector<std::string> refs(std::string_view word, int nth = 0) const {
    return refs(at(word, nth));
  }
};

using Refs = std::vector<std::string>;

}  // namespace

TEST_CASE("references: two loops' variables are two names") {
  Indexed m(
      "for i in 0..2 {\n"
      "  A[i] = JOINT i 0 0 1 /GROUNDED\n"
      "}\n"
      "for i in 0..2 {\n"
      "  B[i] = JOINT i 5 0 1\n"
      "  T[i] = TENDON A[i] B[i] 4 1e9 0.5\n"
      "}\n");
  REQUIRE(m.checked.model);
  CHECK(m.refs("i", 0) == Refs{"1:5", "2:5", "2:16"});
  CHECK(m.refs("i", 3) == Refs{"4:5", "5:5", "5:16", "6:5", "6:19", "6:24"});
  CHECK(m.refs("A", 1) == Refs{"2:3", "6:17"});  // a node made in a loop is the file's
}

TEST_CASE("references: a submodel's names, its members and its instance's arguments") {
  Indexed m(
      "submodel Side(A, B, L = 21 mm) {\n"
      "  K = JOINT 20 8 5 0.5\n"
      "  S1 = TENDON A K L 1e9 0.5\n"
      "  S2 = TENDON K B 9 1e9 0.5\n"
      "}\n"
      "P = JOINT 0 0 0 1 /GROUNDED\n"
      "Q = JOINT 40 0 0 1 /GROUNDED\n"
      "K = JOINT 20 0 0 0.5\n"
      "let normal = (0, 0, 1)\n"
      "radial = Side P K L=22 mm\n"
      "ulnar = MIRROR radial normal=normal\n"
      "M = MUSCLE radial.K Q 15 1e9 0.5\n"
      "N = MUSCLE ulnar.K K 15 1e9 0.5\n");
  REQUIRE(m.checked.model);
  // the submodel's K: its definition, its body's uses, and `radial.K` / `ulnar.K` outside
  CHECK(m.refs("K", 0) == Refs{"2:3", "3:17", "4:15", "12:19", "13:18"});
  // the file's K: the instance's port argument and the last muscle's end, nothing inside
  CHECK(m.refs("K", 3) == Refs{"8:1", "10:17", "13:20"});
  // the parameter L: its default's name, its use in the body, the instance's `L=`
  CHECK(m.refs("L", 0) == Refs{"1:21", "3:19", "10:19"});
  CHECK(m.refs("L", 2) == m.refs("L", 0));
  // `normal=` is the mirror's keyword, not the let; the value after it is
  CHECK(m.refs("normal", 0) == Refs{"9:5", "11:30"});
  CHECK(m.index->defs_at(m.checked.file, m.at("normal", 1)).empty());
  // the submodel's name is used where it is instantiated
  CHECK(m.refs("Side", 1) == Refs{"1:10", "10:10"});
  CHECK(m.refs("radial", 0) == Refs{"10:1", "11:16", "12:12"});
}

TEST_CASE("references: lets of sibling scopes, and values against nodes of one spelling") {
  Indexed m(
      "param w = 2 N\n"
      "P = JOINT 0 0 0 1 /GROUNDED\n"
      "C = JOINT 0 -5 0 1\n"
      "T = TENDON P C 4 1e9 0.5\n"
      "if w > 1 N {\n"
      "  let s = 2\n"
      "  case I { load C (0, -s * w, 0) }\n"
      "} else {\n"
      "  let s = 3\n"
      "  case I { load C (0, -s * w, 0) }\n"
      "}\n");
  CHECK(m.refs("s", 0) == Refs{"6:7", "7:24"});
  CHECK(m.refs("s", 2) == Refs{"9:7", "10:24"});
  CHECK(m.refs("w", 0) == Refs{"1:7", "5:4", "7:28", "10:28"});
}

TEST_CASE("references: one name made in both branches of an `if` is one name") {
  Indexed m(
      "submodel Side(A) {\n"
      "  K = JOINT 20 8 5 0.5\n"
      "  S = TENDON A K 21 1e9 0.5\n"
      "}\n"
      "variant v = one | two\n"
      "P = JOINT 0 0 0 1 /GROUNDED\n"
      "if v == \"one\" {\n"
      "  r = Side P\n"
      "} else {\n"
      "  r = Side P\n"
      "}\n"
      "M = MUSCLE r.K P 15 1e9 0.5\n");
  REQUIRE(m.checked.model);
  CHECK(m.refs("r", 0) == Refs{"8:3", "10:3", "12:12"});
  CHECK(m.refs("r", 1) == m.refs("r", 0));
}
