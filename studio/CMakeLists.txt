# studio: the local web server of `sinew studio` (cpp-httplib, Debian's libcpp-httplib-dev)
# over the engine (check, compile, solve) and report (the run JSON). It serves the page that
# web/ bundles, found at run time as support's Resource::web.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
sinew_library(NAME studio
  SOURCES guard.cpp files.cpp api.cpp move.cpp server.cpp
  DEPS sinew::report sinew::engine
  PRIVATE_DEPS PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json)
