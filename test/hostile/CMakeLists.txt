# Numerical hostility: zero-length elements, coincident nodes, huge and tiny moduli, loads with
# no equilibrium, NaN/inf from --set; and the no-allocation check of the solver loops.
sinew_test(NAME hostile_tests
  SOURCES numeric_test.cpp
  DEPS sinew::engine sinew::frontend sinew::runtime sinew::lint sinew::ir sinew::support)

# Its own binary: it replaces the global operator new.
sinew_test(NAME hostile_alloc_tests
  SOURCES alloc_test.cpp
  DEPS sinew::runtime)

# The sinew binary with hostile --set values (built only once the executable exists).
if(TARGET sinew)
  sinew_test(NAME hostile_cli_tests SOURCES cli_test.cpp DEPS sinew::support)
  target_compile_definitions(hostile_cli_tests PRIVATE SINEW_BINARY="$<TARGET_FILE:sinew>")
  add_dependencies(hostile_cli_tests sinew)
endif()
