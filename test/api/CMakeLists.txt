# The public C++ API (include/sinew/sinew.hpp), through the shared library as users link it.
if(TARGET sinew_api)
  sinew_test(NAME api_tests
    SOURCES compile_test.cpp solver_test.cpp builder_test.cpp threads_test.cpp
    DEPS sinew::sinew Threads::Threads)
endif()
