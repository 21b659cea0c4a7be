// The driver is written in terms of the engine's session, pipeline and reports.
#pragma once

namespace sinew::engine {}
namespace sinew::cli {
using namespace sinew::engine;
}  // namespace sinew::cli
