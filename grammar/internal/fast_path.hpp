// PRIVATE to grammar/ (and its tests): the switch for the hand-written scanner of plain netlist
// lines (plain_line.cpp). No PEGTL here, so tests can include it.
#pragma once

namespace sinew::grammar {

/// Whether parse() tries the scanner before the grammar on each unit (default: on, per
/// thread). Tests turn it off to check that both give the same syntax tree.
void set_fast_path(bool on);
bool fast_path_enabled();

}  // namespace sinew::grammar
