// Test helpers: compile a string, look at the diagnostics' codes.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "frontend/compile.hpp"
#include "support/diagnostics.hpp"
#include "support/render.hpp"

namespace sinew::test {

struct Compiled {
  support::SourceManager sm;
  support::DiagnosticEngine diags{sm};
  std::optional<ir::Model> model;

  std::vector<std::string> codes() const {
    std::vector<std::string> out;
    for (const auto& d : diags.sorted()) out.emplace_back(support::code_info(d.code).code);
    return out;
  }
  std::string text() const { return support::render_text_all(diags.sorted(), sm); }
  bool has(std::string_view code) const {
    for (const auto& c : codes())
      if (c == code) return true;
    return false;
  }
};

inline void compile_text(Compiled& c, const std::string& text,
                         const frontend::CompileOptions& opt = {}) {
  support::FileId f = c.sm.add("test.sinew", text);
  c.model = frontend::compile(f, c.sm, c.diags, opt);
}

}  // namespace sinew::test
