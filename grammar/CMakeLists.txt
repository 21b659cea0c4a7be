# grammar: PEGTL rules and the syntax tree. PEGTL is PRIVATE: it never leaks into a header.
sinew_library(NAME grammar
  SOURCES parse.cpp tree.cpp encoding.cpp plain_line.cpp expr_alloc.cpp format.cpp names.cpp
  DEPS sinew::support
  PRIVATE_DEPS taocpp::pegtl)
