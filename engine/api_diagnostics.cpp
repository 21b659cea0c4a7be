// sinew::Diagnostics: the engine's diagnostics as values, and its three renderers.
#include "engine/api_internal.hpp"
#include "support/render.hpp"
#include "support/utf8.hpp"

namespace sinew {
namespace {

Level level_of(support::Severity s) {
  switch (s) {
    case support::Severity::note:
      return Level::note;
    case support::Severity::help:
      return Level::help;
    case support::Severity::warning:
      return Level::warning;
    case support::Severity::error:
      return Level::error;
  }
  return Level::error;
}

std::optional<Location> location_of(const support::SourceManager& sm, const support::Span& span) {
  if (!span.valid() || static_cast<size_t>(span.file.value) >= sm.size()) return std::nullopt;
  const support::SourceFile& file = sm.file(span.file);
  const support::LineCol at = file.line_col(span.begin);
  std::string_view text = file.text();
  const size_t begin = std::min<size_t>(span.begin, text.size());
  const size_t end = std::clamp<size_t>(span.end, begin, text.size());
  return Location{support::valid_utf8(file.path()), static_cast<int>(at.line), static_cast<int>(at.column),
                  static_cast<int>(support::count_code_points(text.substr(begin, end - begin)))};
}

// Every string of a value is UTF-8 (a byte that is not becomes U+FFFD, as in the JSON
// rendering): a file name or a message may quote bytes of a file in another encoding.
Diagnostic value_of(const support::Diagnostic& d, const support::SourceManager& sm) {
  using support::valid_utf8;
  const support::CodeInfo& info = support::code_info(d.code);
  Diagnostic out;
  out.code = std::string(info.code);
  out.name = std::string(info.name);
  out.level = level_of(d.severity);
  out.message = valid_utf8(d.message);
  if (const support::Label* primary = d.primary()) {
    out.location = location_of(sm, primary->span);
    out.label = valid_utf8(primary->text);
  }
  for (const support::Child& c : d.children) {
    DiagnosticNote note{level_of(c.level), valid_utf8(c.message), std::nullopt};
    if (c.span) note.location = location_of(sm, *c.span);
    out.notes.push_back(std::move(note));
  }
  for (const support::Fix& f : d.fixes)
    if (auto at = location_of(sm, f.span))
      out.fixes.push_back({valid_utf8(f.message), *at, valid_utf8(f.replacement)});
  return out;
}

const Diagnostics::Impl& empty_impl() {
  static const Diagnostics::Impl empty;
  return empty;
}

}  // namespace

Diagnostics snapshot(std::shared_ptr<const engine::Session> session,
                     const support::DiagnosticEngine& engine) {
  auto impl = std::make_shared<Diagnostics::Impl>();
  impl->raw = engine.sorted();
  for (const support::Diagnostic& d : impl->raw) {
    if (d.suppressed) continue;
    impl->values.push_back(value_of(d, engine.sources()));
  }
  impl->errors = engine.error_count();
  impl->warnings = engine.warning_count();
  impl->session = std::move(session);
  return Diagnostics(std::move(impl));
}

Diagnostics::Diagnostics() = default;
Diagnostics::~Diagnostics() = default;
Diagnostics::Diagnostics(const Diagnostics&) = default;
Diagnostics& Diagnostics::operator=(const Diagnostics&) = default;
Diagnostics::Diagnostics(Diagnostics&&) noexcept = default;
Diagnostics& Diagnostics::operator=(Diagnostics&&) noexcept = default;
Diagnostics::Diagnostics(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

const std::vector<Diagnostic>& Diagnostics::all() const {
  return (impl_ ? *impl_ : empty_impl()).values;
}
size_t Diagnostics::error_count() const { return impl_ ? impl_->errors : 0; }
size_t Diagnostics::warning_count() const { return impl_ ? impl_->warnings : 0; }

namespace {
const support::SourceManager& sources_of(const Diagnostics::Impl* impl) {
  static const support::SourceManager none;
  return impl && impl->session ? impl->session->sources() : none;
}
}  // namespace

std::string Diagnostics::text(bool color) const {
  support::TextOptions options;
  options.color = color;
  return support::render_text_all(impl_ ? impl_->raw : std::vector<support::Diagnostic>{},
                                  sources_of(impl_.get()), options);
}

std::string Diagnostics::json() const {
  return support::render_json(impl_ ? impl_->raw : std::vector<support::Diagnostic>{},
                              sources_of(impl_.get()));
}

std::string Diagnostics::sarif() const {
  return support::render_sarif(impl_ ? impl_->raw : std::vector<support::Diagnostic>{},
                               sources_of(impl_.get()), engine::version());
}

}  // namespace sinew
