# lsp: the language server of `sinew lsp` (LSP 3.17 over stdio, JSON-RPC with nlohmann-json)
# over the engine's documents for editors. The driver links it; it reads and writes streams.
sinew_library(NAME lsp
  SOURCES transport.cpp positions.cpp server.cpp serve.cpp sync.cpp features.cpp format_range.cpp completion.cpp
          signature.cpp rename.cpp
  DEPS sinew::engine nlohmann_json::nlohmann_json)
