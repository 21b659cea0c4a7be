// libFuzzer target: arbitrary bytes through the grammar (PEGTL rules, recovery, tree builder).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "test/fuzz/fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sinew::fuzz::parse_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
