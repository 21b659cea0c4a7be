# `sinew compare` and `sinew svg`, general commands (no study is known here): the pure table,
# findings and picture code and the model-solving helpers in sinew_compare (unit-tested in
# test/compare and used by the studies' tests), the two sub-commands linked into the driver.
sinew_library(NAME compare LAYER apps/sinew
  SOURCES compare_table.cpp compare_findings.cpp compare_run.cpp svg_network.cpp svg_labels.cpp
          svg_chart.cpp svg_sweep.cpp
  DEPS sinew::runtime sinew::ir sinew::support fmt::fmt nlohmann_json::nlohmann_json)
target_sources(sinew PRIVATE compare.cpp compare_robust.cpp svg_cmd.cpp)
target_link_libraries(sinew PRIVATE sinew::compare)
