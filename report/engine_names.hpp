// The driver, its reports and batch are written in terms of the engine's session, pipeline
// and reports (they keep the namespace sinew::cli of the one folder they came from).
#pragma once

namespace sinew::engine {}
namespace sinew::cli {
using namespace sinew::engine;
}  // namespace sinew::cli
