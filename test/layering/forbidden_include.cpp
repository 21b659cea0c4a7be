// Compiled with the runtime's include paths only (its layer and those of ir and support):
// must fail, the runtime may not include the frontend. allowed_include.cpp is the control.
#include "frontend/compile.hpp"
