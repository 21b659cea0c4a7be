# The extensor example: the comparison table and pictures (pure), and the solved models of
# studies/extensor (the paper's qualitative findings).
if(TARGET sinew_compare AND TARGET sinew_frontend)
  sinew_test(NAME extensor_tests
    SOURCES table_test.cpp picture_test.cpp model_test.cpp arms_test.cpp findings_test.cpp
      hessian_test.cpp
    DEPS sinew::compare sinew::engine sinew::frontend sinew::runtime sinew::ir sinew::support
      nlohmann_json::nlohmann_json)
endif()

# The sweeps through the binary (heavy: not under the sanitizers, where the same solver code
# runs in runtime_tests' property test).
if(TARGET sinew AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  sinew_test(NAME extensor_sweep_tests SOURCES sweep_test.cpp DEPS sinew::support)
  target_compile_definitions(extensor_sweep_tests PRIVATE SINEW_BINARY="$<TARGET_FILE:sinew>")
  add_dependencies(extensor_sweep_tests sinew)
endif()
