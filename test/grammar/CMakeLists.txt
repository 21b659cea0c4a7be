sinew_test(NAME grammar_tests
  SOURCES grammar_test.cpp robustness_test.cpp fast_path_test.cpp names_test.cpp
  DEPS sinew::grammar sinew_tree_dump)
