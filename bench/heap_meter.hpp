// Heap accounting for the benchmark binaries: replaces the global operator new/delete (in
// heap_meter.cpp, linked only into bench executables) to track live and peak heap bytes, so
// each benchmark reports the peak heap it needed (bytes) without reading /proc.
#pragma once
#include <cstddef>

namespace sinew::bench {

/// Bytes currently allocated through operator new (and CHOLMOD's SuiteSparse_config malloc).
size_t heap_live_bytes();
/// Largest value heap_live_bytes() reached since the last reset_heap_peak().
size_t heap_peak_bytes();
/// Starts a new peak measurement from the current live size.
void reset_heap_peak();

}  // namespace sinew::bench
