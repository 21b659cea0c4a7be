// -Werror, -W<code|name>, -Wno-<code|name>, -Werror=<code|name> -> support::SeverityPolicy.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "engine/session.hpp"
#include "support/diagnostics.hpp"

namespace sinew::engine {

/// Parses the values that followed `-W` (e.g. "error", "no-W1001", "error=unused-param").
/// An unknown code or name is reported as E0007 with a did-you-mean on the option's text;
/// returns nullopt then. Later flags override earlier ones for the same code.
std::optional<support::SeverityPolicy> parse_warning_flags(const std::vector<std::string>& flags,
                                                           Session& session);

}  // namespace sinew::engine
