// engine/document_index: identifiers at a position, written names, outline, occurrences.
#include "engine/document_index.hpp"

#include <catch2/catch.hpp>

using namespace sinew::engine;

namespace {

std::string ident(std::string_view text, std::string_view at, size_t into = 0) {
  auto found = identifier_at(text, static_cast<uint32_t>(text.find(at) + into));
  return found ? std::string(text.substr(found->first, found->second - found->first)) : "-";
}

}  // namespace

TEST_CASE("identifier_at: names, not comments, strings, units or numbers") {
  const std::string text = "A1 = JOINT 0 0 0 12mm % J2 here\nlet s = \"J3\"; let t = s\n";
  CHECK(ident(text, "A1") == "A1");
  CHECK(ident(text, "A1", 2) == "A1");  // just after it
  CHECK(ident(text, "J2") == "-");
  CHECK(ident(text, "J3") == "-");
  CHECK(ident(text, "mm") == "-");
  CHECK(ident(text, "s\n") == "s");
  CHECK(ident(text, "JOINT", 3) == "JOINT");
}

TEST_CASE("written_name_at: literal indexes and member paths") {
  const std::string text = "X = TENDON radial.M band[2].A J[3] J[i]";
  auto at = [&](std::string_view word) {
    auto b = static_cast<uint32_t>(text.find(word));
    return written_name_at(text, b, b + static_cast<uint32_t>(word.size()));
  };
  CHECK(at("M") == "radial.M");
  CHECK(at("radial") == "radial.M");
  CHECK(at("A") == "band[2].A");
  CHECK(at("J[3]").substr(0, 4) == "J[3]");
  auto j = static_cast<uint32_t>(text.rfind("J[i]"));
  CHECK(written_name_at(text, j, j + 1) == "J");
}

TEST_CASE("the index: an outline with nesting, definitions and occurrences") {
  DocumentStore store;
  store.open("/nonexistent/idx/m.sinew",
             "let L = 10 mm\n"
             "submodel Band(A, B, r = 0.5 mm) {\n  M = JOINT 1 1 0 1\n"
             "  S = TENDON A M L 1e9 r\n}\n"
             "P = JOINT 0 0 0 1 /GROUNDED\nQ = JOINT 20 0 0 1 /GROUNDED\n"
             "b = Band P Q\n"
             "for i in 0..2 { K[i] = JOINT i 5 0 1 /GROUNDED }\n"
             "if L > 5 mm { Z = TENDON P Q L 1e9 0.5 }\n"
             "case I { load b.M (0, -1, 0) N }\n",
             1);
  CheckedDocument checked = check_document(store, "/nonexistent/idx/m.sinew");
  REQUIRE(checked.model);
  DocumentIndex index(checked);
  REQUIRE(index.files().size() == 1);
  std::vector<std::string> top;
  for (const auto& d : index.files()[0].defs) top.push_back(d.written);
  CHECK(top == std::vector<std::string>{"L", "Band", "P", "Q", "b", "i", "Z", "I"});
  const NameDef& band = index.files()[0].defs[1];
  CHECK(band.kind == NameKind::submodel);
  REQUIRE(band.children.size() == 5);  // A, B, r, M, S
  CHECK(band.children[2].kind == NameKind::parameter);
  CHECK(index.find("K").size() == 1);
  CHECK(index.find("K")[0]->written == "K[i]");
  CHECK(index.occurrences("L").size() == 4);
  CHECK(index.occurrences("GROUNDED").empty());  // flags are not names
  const std::string hover = index.describe(*index.find("M")[0], "b.M");
  CHECK(hover.find("free node at (1, 1, 0) mm") != std::string::npos);
  CHECK(hover.find("in instance") != std::string::npos);
  CHECK(index.describe(*index.find("K")[0]).find("`K[0]`, `K[1]`, `K[2]`") != std::string::npos);
}
