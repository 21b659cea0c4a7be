# `sinew compare` and `sinew svg` (owned by the extensor example): the pure table / picture
# code and the model-solving helpers in sinew_compare (unit-tested in test/extensor), the two
# sub-commands linked into the driver.
sinew_library(NAME compare LAYER apps/sinew
  SOURCES compare_table.cpp compare_run.cpp svg_network.cpp svg_labels.cpp svg_chart.cpp
          svg_sweep.cpp
  DEPS sinew::runtime sinew::ir sinew::support fmt::fmt)
target_sources(sinew PRIVATE compare.cpp compare_robust.cpp svg_cmd.cpp)
target_link_libraries(sinew PRIVATE sinew::compare)
