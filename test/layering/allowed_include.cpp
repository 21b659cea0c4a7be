// Compiled with the runtime's include paths only: must compile (the control of
// forbidden_include.cpp).
#include "ir/model.hpp"
#include "support/diagnostics.hpp"
