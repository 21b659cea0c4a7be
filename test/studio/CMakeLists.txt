# `sinew studio`: the request guard without a server; the server's refusals over HTTP
# (Python, standard library only); and the page in headless Chromium (node + puppeteer-core).
sinew_test(NAME studio_tests SOURCES guard_test.cpp move_test.cpp DEPS sinew::studio)

find_package(Python3 COMPONENTS Interpreter)
if(TARGET sinew AND Python3_Interpreter_FOUND)
  add_test(NAME studio_security
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/studio_security_test.py
                   $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/security)
  set_tests_properties(studio_security PROPERTIES TIMEOUT 120)
endif()

# The browser test needs the page (web/ built), node and chromium; without one of them it is
# skipped (exit 77) with the reason. Under a sanitizer build (asan preset) it is skipped too:
# Chromium is not instrumented and the ASan sinew makes each solve several times slower; the
# ci preset runs it.
if(SINEW_WEB_BUILT AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME studio_browser
           COMMAND ${SINEW_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/studio_browser_test.mjs
                   $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(studio_browser PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
else()
  add_test(NAME studio_browser COMMAND ${CMAKE_COMMAND} -E echo
           "SKIPPED: studio_browser needs the page built (node, npm) and no sanitizer build")
  set_tests_properties(studio_browser PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
endif()
