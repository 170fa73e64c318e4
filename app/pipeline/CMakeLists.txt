# poecal::pipeline: the workflow as a library. Each command's logic on typed
# options (calibrate, demo, simulate, render, report, compare, compensate,
# plan, export), writing staged output folders, so that every command can be
# called and tested from C++; the records of its results; the figures.
add_library(poecal_pipeline
  src/compare_record.cpp
  src/option_values.cpp
  src/result_record.cpp
)
add_library(poecal::pipeline ALIAS poecal_pipeline)
target_include_directories(poecal_pipeline PUBLIC include PRIVATE src)
target_link_libraries(poecal_pipeline
  PUBLIC poecal::io poecal::record poecal::render poecal::reports
  PRIVATE fmt::fmt poecal_warnings)
