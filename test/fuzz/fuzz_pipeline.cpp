// libFuzzer target: arbitrary bytes through the whole pipeline of `sinew check` and `sinew run`
// (engine/pipeline.hpp): compile, verify, lint, then both solvers on the first cases with a
// small iteration cap. A converged case with a non-finite number aborts.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "test/fuzz/fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sinew::fuzz::pipeline_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
