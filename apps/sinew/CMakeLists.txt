# apps/sinew: the `sinew` command-line driver (CLI11 only here): argument parsing, the
# sub-commands, exit codes. Everything it does is the engine's, report's and batch's.
add_executable(sinew main.cpp options.cpp run.cpp check.cpp ir_command.cpp explain.cpp
                     batch.cpp merge.cpp completion.cpp lsp.cpp fmt.cpp sweep.cpp sweep_solved.cpp
                     studio_args.cpp studio_exec.cpp fmt_linked.cpp)
sinew_layer(sinew PRIVATE apps/sinew)
# build/<preset>/bin/sinew: one place in every build tree, whatever the source layout.
set_target_properties(sinew PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(sinew PRIVATE sinew::batch sinew::report sinew::lsp sinew::engine CLI11::CLI11
                                    nlohmann_json::nlohmann_json)
sinew_warnings(sinew)
# libstdc++, libgcc and fmt (fmt_linked.cpp) linked in: loading them (libstdc++'s relocations
# above all) was a third of every start (docs/performance.md). `sinew` exports no C++
# interface and loads no C++ library (CHOLMOD is C), so no second copy of them can meet its own.
# --as-needed drops libfmt.so, which the libraries' link interface still names.
# Not under the sanitizers: their runtimes replace operator new and expect libstdc++ shared.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  target_link_options(sinew PRIVATE -static-libstdc++ -static-libgcc -Wl,--as-needed)
endif()
# `sinew studio` runs this executable from beside it (studio_exec.cpp): the HTTP server's
# libraries load for that command only.
add_executable(sinew-studio studio_main.cpp studio.cpp studio_args.cpp)
sinew_layer(sinew-studio PRIVATE apps/sinew)
set_target_properties(sinew-studio PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(sinew-studio PRIVATE sinew::studio sinew::engine CLI11::CLI11)
sinew_warnings(sinew-studio)
add_dependencies(sinew sinew-studio)  # building `sinew` builds what `sinew studio` runs
include(compare.cmake)  # sinew compare, sinew svg

# The man page and the shell completions, generated from the driver's own options (sinew
# completion), installed by cmake/SinewInstall.cmake.
set(_sinew_share ${PROJECT_BINARY_DIR}/share)
set(SINEW_SHELL_FILES ${_sinew_share}/man/man1/sinew.1
                      ${_sinew_share}/bash-completion/completions/sinew
                      ${_sinew_share}/zsh/site-functions/_sinew
                      ${_sinew_share}/fish/vendor_completions.d/sinew.fish)
add_custom_command(
  OUTPUT ${SINEW_SHELL_FILES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_sinew_share}/man/man1
          ${_sinew_share}/bash-completion/completions ${_sinew_share}/zsh/site-functions
          ${_sinew_share}/fish/vendor_completions.d
  COMMAND sinew completion man -o ${_sinew_share}/man/man1/sinew.1
  COMMAND sinew completion bash -o ${_sinew_share}/bash-completion/completions/sinew
  COMMAND sinew completion zsh -o ${_sinew_share}/zsh/site-functions/_sinew
  COMMAND sinew completion fish -o ${_sinew_share}/fish/vendor_completions.d/sinew.fish
  DEPENDS sinew
  COMMENT "man page and shell completions"
  VERBATIM)
add_custom_target(sinew_shell_files ALL DEPENDS ${SINEW_SHELL_FILES})
