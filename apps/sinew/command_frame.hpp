// The frame every model command shares: render the session's diagnostics, then pick the exit
// code (session.hpp's Exit): a usage or I/O error wins; then the command's own code (3, not
// converged) over the errors it reported (S7001 ...).
#pragma once
#include <string>
#include <utility>

#include "engine/pipeline.hpp"
#include "engine/session.hpp"

namespace sinew::cli {

inline int finish(engine::Session& session, const engine::CommonOptions& common, int code) {
  session.render(common);
  const int from_diagnostics = session.exit_code();
  if (from_diagnostics == engine::kUsage || code == engine::kOk) return from_diagnostics;
  return code;
}

/// Compiles and verifies `file` with the command's options, calls `act(model, options,
/// session)` (its exit code) when that worked, and finishes.
template <class Act>
int on_compiled_model(const engine::CommonOptions& common, const std::string& file, Act&& act) {
  engine::Session session;
  int code = engine::kOk;
  if (auto options = engine::command_options(common, session))
    if (auto model = engine::compile_and_verify(file, *options, session))
      code = std::forward<Act>(act)(*model, *options, session);
  return finish(session, common, code);
}

}  // namespace sinew::cli
