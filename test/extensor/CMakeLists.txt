# The extensor example: the comparison table and pictures (pure), and the solved models of
# examples/extensor (the paper's qualitative findings).
if(TARGET sinew_compare AND TARGET sinew_frontend)
  sinew_test(NAME extensor_tests
    SOURCES table_test.cpp picture_test.cpp model_test.cpp
    DEPS sinew::compare sinew::frontend sinew::runtime sinew::ir sinew::support)
endif()
