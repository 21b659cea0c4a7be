# support: sources, spans, diagnostics and their renderers, run-time resources. Depends on fmt.
sinew_library(NAME support
  SOURCES source.cpp diagnostics.cpp json_writer.cpp render_text.cpp render_json.cpp render_sarif.cpp
          resources.cpp utf8.cpp json_depth.cpp
  DEPS fmt::fmt
  PRIVATE_DEPS ${CMAKE_DL_LIBS})
# The build tree's fallback for resources (resources.hpp): only objects inside this build tree
# read the source tree; an installed one reads its own share/sinew.
set_property(SOURCE resources.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SINEW_BUILD_DIR="${PROJECT_BINARY_DIR}")
