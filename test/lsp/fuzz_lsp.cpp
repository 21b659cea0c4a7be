// libFuzzer target: arbitrary bytes as a client's input to the server (framing, JSON-RPC,
// every method). Seed with test/lsp/transcript.hpp's session (fuzz_lsp -seed_inputs=...).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "lsp/server.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::ostringstream out;
  sinew::lsp::serve(in, out);
  return 0;
}
