# ir: the network IR, its verifier, printer, JSON form and lint passes. Depends on support only.
sinew_library(NAME ir
  SOURCES model.cpp verify.cpp print.cpp json.cpp
  DEPS sinew::support)

# Lint passes: a separate target over the same IR (still only ir + support).
sinew_library(NAME lint
  SOURCES lint/lint.cpp
  DEPS sinew::ir sinew::support)
