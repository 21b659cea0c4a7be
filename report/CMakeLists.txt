# report: results as tables, CSV and JSON, joint angles, and atomic output files.
sinew_library(NAME report
  SOURCES results.cpp joints.cpp output.cpp arms.cpp csv_tables.cpp sensitivity.cpp
  DEPS sinew::engine sinew::runtime sinew::ir sinew::support)
