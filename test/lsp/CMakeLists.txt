# `sinew lsp` driven by a scripted client (lsp_client.py): a whole session, and hostile input.
# lsp_latency.py measures diagnostics after a change (docs/lsp.md); it is not a test.
find_package(Python3 COMPONENTS Interpreter)
if(TARGET sinew AND Python3_Interpreter_FOUND)
  add_test(NAME lsp_session
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lsp_session_test.py
                   $<TARGET_FILE:sinew> ${CMAKE_CURRENT_BINARY_DIR}/session)
  add_test(NAME lsp_robustness
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lsp_robustness_test.py
                   $<TARGET_FILE:sinew>)
  add_test(NAME lsp_meaning
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lsp_meaning_test.py
                   $<TARGET_FILE:sinew> ${CMAKE_CURRENT_BINARY_DIR}/meaning)
  set_tests_properties(lsp_session lsp_robustness lsp_meaning PROPERTIES TIMEOUT 120)
endif()

# The protocol pieces without a process: framing, UTF-16 positions, URIs; serve() over a whole
# session and over mutated ones.
sinew_test(NAME lsp_tests
  SOURCES transport_test.cpp positions_test.cpp serve_test.cpp document_index_test.cpp name_uses_test.cpp
          format_range_test.cpp
  DEPS sinew::lsp)

# The server's input fuzzed (`cmake --preset fuzz`, then `--target fuzz_lsp`).
if(SINEW_FUZZ)
  add_executable(fuzz_lsp fuzz_lsp.cpp)
  target_link_libraries(fuzz_lsp PRIVATE sinew::lsp)
  target_compile_options(fuzz_lsp PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_lsp PRIVATE -fsanitize=fuzzer)
  sinew_warnings(fuzz_lsp)
endif()
