// What an allocation really takes from the heap, for the elaboration memory limit
// (CompileOptions::memory_limit): glibc's malloc hands out chunks of 16-byte multiples with
// an 8-byte header, at least 32 bytes. Counting the requested sizes alone charged about half
// of the measured peak (issue 14).
#pragma once
#include <cstddef>
#include <string>

namespace sinew::ir {

/// Bytes of the chunk one allocation of `n` bytes takes.
constexpr size_t heap_chunk(size_t n) {
  size_t chunk = (n + 8 + 15) / 16 * 16;
  return chunk < 32 ? 32 : chunk;
}

/// Heap bytes behind a string (none while it fits in the short-string buffer).
inline size_t string_heap(const std::string& s) {
  return s.capacity() > 15 ? heap_chunk(s.capacity() + 1) : 0;
}

/// Heap bytes behind a string of `length` characters built once (capacity = length).
constexpr size_t string_heap(size_t length) { return length > 15 ? heap_chunk(length + 1) : 0; }

}  // namespace sinew::ir
