// libFuzzer target: the hand-written scanner of plain netlist lines must build exactly the
// syntax tree and diagnostics the PEGTL grammar builds, for any bytes (differential fuzzing).
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "test/fuzz/tree_dump.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string mismatch = sinew::fuzz::fast_path_mismatch(text);
  if (!mismatch.empty()) {
    std::fputs(mismatch.c_str(), stderr);
    std::abort();
  }
  return 0;
}
