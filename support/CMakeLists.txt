# support: sources, spans, diagnostics and their renderers. Depends on fmt only.
sinew_library(NAME support
  SOURCES source.cpp diagnostics.cpp json_writer.cpp render_text.cpp render_json.cpp render_sarif.cpp
  DEPS fmt::fmt)
