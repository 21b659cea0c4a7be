# ir: the network IR, its verifier, printer, JSON form and lint passes. Depends on support only.
sinew_library(NAME ir
  SOURCES model.cpp frames.cpp verify.cpp print.cpp json.cpp
  DEPS sinew::support)
