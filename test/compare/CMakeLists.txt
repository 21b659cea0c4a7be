# `sinew compare`'s general parts, without any study: the findings language (compare_findings).
if(TARGET sinew_compare)
  sinew_test(NAME compare_tests SOURCES findings_test.cpp DEPS sinew::compare sinew::support)
endif()
