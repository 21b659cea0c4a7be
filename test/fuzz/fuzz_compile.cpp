// libFuzzer target: arbitrary bytes through the whole compiler (parse, resolve, evaluate,
// unroll, instantiate, mirror, lower) and then the IR verifier and the lint passes.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "test/fuzz/fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sinew::fuzz::compile_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
